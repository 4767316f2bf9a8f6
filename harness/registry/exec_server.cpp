#include "harness/registry/exec_server.hpp"

#include <omp.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <opencv2/core.hpp>

#include "harness/core/error.hpp"
#include "harness/core/memory.hpp"
#include "harness/registry/exec_protocol.hpp"
#include "harness/registry/external_method.hpp"

namespace rgbd {
namespace {

using nlohmann::json;

struct Session {
  const Registry& registry;
  std::string key;
  std::unique_ptr<RegistrationMethod> method;
  SequenceInfo info;
  std::map<size_t, std::unique_ptr<PreparedFrame>> frames;
  std::map<std::pair<size_t, size_t>, PairResult> pairs;  ///< kept for `previous` and optimise
  const PairResult* last_pair = nullptr;

  json describe() const {
    const MethodInfo& m = registry.find(key);
    json params = json::array();
    for (const auto& p : m.params) params.push_back(protocol::to_json(p));
    return json{{"ok", true},       {"protocol", protocol::kVersion},
                {"name", m.key},    {"summary", m.summary},
                {"paper", m.paper}, {"params", params}};
  }

  json create(const json& req) {
    std::map<std::string, std::string> given;
    const json params = req.value("params", json::object());
    for (auto it = params.begin(); it != params.end(); ++it)
      given[it.key()] = it.value().is_string() ? it.value().get<std::string>() : it.value().dump();
    method = registry.create(key, given);
    // A method with a global step needs every pair: say so, and the harness runs it in one worker.
    const bool global = has_global_step(registry.find(key), *method);
    return json{{"ok", true}, {"sequential", method->sequential()}, {"global", global}};
  }

  json begin_sequence(const json& req) {
    info.name = req.value("name", "");
    info.root = req.value("root", "");
    info.frames = req.value("frames", size_t(0));
    info.landmark_library = req.value("landmark_library", "");
    info.intrinsics = protocol::intrinsics_from_json(req.at("intrinsics"));
    info.threads = 1;
    frames.clear();
    pairs.clear();
    last_pair = nullptr;
    need().begin_sequence(info);
    return json{{"ok", true}};
  }

  json prepare(const json& req) {
    RgbdFrame f;
    f.index = req.at("frame");
    f.stamp = req.at("stamp");
    f.bgr = protocol::read_image(req.at("colour"));
    f.depth = protocol::read_image(req.at("depth"));
    StageTimes times;
    auto p = need().prepare(f, info.intrinsics, times);
    if (!p) throw InputError("method returned no prepared frame");
    json out{{"ok", true},
             {"keypoints", p->keypoints},
             {"counts", protocol::to_json(p->counts)},
             {"times", protocol::to_json(times.ms)}};
    frames[f.index] = std::move(p);
    return out;
  }

  const PreparedFrame& frame(size_t i) const {
    auto it = frames.find(i);
    if (it == frames.end()) throw InputError("frame " + std::to_string(i) + " was not prepared");
    return *it->second;
  }

  json register_pair(const json& req) {
    PairContext ctx;
    ctx.target_index = req.at("target");
    ctx.source_index = req.at("source");
    ctx.seed = req.at("seed");
    ctx.intrinsics = &info.intrinsics;
    if (req.contains("initial_guess") && !req["initial_guess"].is_null())
      ctx.initial_guess = protocol::pose_from_json(req["initial_guess"], "initial_guess");
    if (req.contains("previous") && !req["previous"].is_null()) ctx.previous = last_pair;
    PairResult r;
    try {
      r = need().register_pair(frame(ctx.target_index), frame(ctx.source_index), ctx);
    } catch (const std::exception& e) {
      r = PairResult{};
      r.failure = plain_message(e.what());
    }
    json out{{"ok", r.ok}, {"counts", protocol::to_json(r.counts)}, {"times", protocol::to_json(r.times.ms)}};
    if (r.ok) {
      out["T"] = protocol::to_json(r.T_target_source);
      out["matches"] = r.matches;
      out["inliers"] = r.inliers;
      out["fitness"] = std::isfinite(r.fitness) ? json(r.fitness) : json(nullptr);
      json corr = json::array();
      for (const auto& [s, t] : r.correspondences) corr.push_back({s.x(), s.y(), s.z(), t.x(), t.y(), t.z()});
      out["correspondences"] = corr;
    } else {
      out["failure"] = r.failure.empty() ? "method reported failure" : r.failure;
    }
    auto& kept = pairs[{ctx.target_index, ctx.source_index}];
    kept = std::move(r);
    release(kept.correspondences);  // sent; optimise() does not read them
    last_pair = &kept;
    return out;
  }

  json optimise(const json& req) {
    SequenceContext sc;
    sc.seed = req.value("seed", uint64_t(0));
    sc.intrinsics = &info.intrinsics;
    const auto idx = req.at("frames").get<std::vector<size_t>>();
    for (size_t i : idx) sc.frames.push_back(&frame(i));
    for (size_t k = 0; k + 1 < idx.size(); ++k) {
      auto it = pairs.find({idx[k], idx[k + 1]});
      if (it == pairs.end())
        throw InputError("optimise: pair " + std::to_string(idx[k]) + "-" + std::to_string(idx[k + 1]) +
                         " was not registered here");
      sc.pairs.push_back(&it->second);
    }
    for (const auto& p : req.at("chained")) sc.chained.push_back(protocol::pose_from_json(p, "chained"));
    const auto g = need().optimise(sc);
    if (!g) return json{{"ok", true}, {"poses", nullptr}};
    json poses = json::array();
    for (const auto& T : g->poses) poses.push_back(protocol::to_json(T));
    return json{{"ok", true},
                {"poses", poses},
                {"counts", protocol::to_json(g->counts)},
                {"times", protocol::to_json(g->times.ms)}};
  }

  RegistrationMethod& need() {
    if (!method) throw InputError("no 'create' request yet");
    return *method;
  }
};

}  // namespace

int serve_method(const Registry& registry, const std::string& key) {
  // The protocol owns the original stdout; whatever the method's libraries print goes to stderr.
  const int protocol_fd = dup(STDOUT_FILENO);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  FILE* out = fdopen(protocol_fd, "w");
  if (!out) return 3;
  omp_set_num_threads(1);  // the harness's parallelism is its worker processes
  cv::setNumThreads(1);
  Session session{registry, key};
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    json reply;
    try {
      const json req = json::parse(line);
      const std::string op = req.value("op", "");
      if (op == "describe")
        reply = session.describe();
      else if (op == "create")
        reply = session.create(req);
      else if (op == "begin_sequence")
        reply = session.begin_sequence(req);
      else if (op == "prepare")
        reply = session.prepare(req);
      else if (op == "register_pair")
        reply = session.register_pair(req);
      else if (op == "optimise")
        reply = session.optimise(req);
      else
        reply = json{{"ok", false}, {"error", "unknown op '" + op + "'"}};
    } catch (const std::exception& e) {
      reply = json{{"ok", false}, {"error", plain_message(e.what())}};
    }
    const std::string text = reply.dump() + "\n";
    std::fwrite(text.data(), 1, text.size(), out);
    std::fflush(out);
  }
  return 0;
}

}  // namespace rgbd
