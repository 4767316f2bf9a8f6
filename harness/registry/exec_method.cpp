#include "harness/registry/exec_method.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include "harness/core/error.hpp"
#include "harness/core/partition.hpp"
#include "harness/registry/child_process.hpp"
#include "harness/registry/exec_protocol.hpp"
#include "harness/registry/external_method.hpp"
#include "harness/registry/plugin_method.hpp"

namespace rgbd {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kTimeoutParam = "exec.timeout_s";
constexpr double kDefaultTimeout = 60.0;

/// One sequence's frame files; removed with the last frame that uses them.
struct FrameFolder {
  fs::path path;
  explicit FrameFolder(fs::path p) : path(std::move(p)) { fs::create_directories(path); }
  ~FrameFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// Where frames are handed over: RGBD_BENCH_EXEC_DIR, else /dev/shm (memory, no disk) when writable,
/// else the system's temporary folder.
fs::path handover_root() {
  if (const char* dir = std::getenv("RGBD_BENCH_EXEC_DIR")) return dir;
  if (access("/dev/shm", W_OK) == 0) return "/dev/shm";
  return fs::temp_directory_path();
}

struct ExecFrame : PreparedFrame {
  size_t index = 0;
  double stamp = 0;
  json colour, depth;  ///< the files' descriptions, sent again to a worker that needs the frame late
  std::shared_ptr<FrameFolder> folder;
  ~ExecFrame() override {
    std::error_code ec;
    if (colour.contains("path")) fs::remove(colour["path"].get<std::string>(), ec);
    if (depth.contains("path")) fs::remove(depth["path"].get<std::string>(), ec);
  }
};

/// A request and its answer, timed; the answer already parsed. ChildError / InputError propagate.
struct Exchange {
  json answer;
  double wall_ms = 0, cpu_ms = 0;
};

Exchange exchange(ChildProcess& child, const json& request, double timeout_s) {
  const double cpu0 = child.cpu_ms();
  Stopwatch wall;
  const std::string line = child.request(request.dump(), timeout_s);
  Exchange e;
  e.wall_ms = wall.elapsed_ms();
  e.cpu_ms = child.cpu_ms() - cpu0;
  e.answer = protocol::parse_answer(line, request.value("op", "request"));
  return e;
}

/// The child's stage times, plus the wall time they leave unexplained as "exec.protocol".
StageTimes request_times(const Exchange& e, const std::string& extra_stage = "") {
  StageTimes t;
  for (const auto& [k, v] : protocol::named_from_json(e.answer.value("times", json::object())))
    t.add(extra_stage.empty() ? k : extra_stage, v);
  t.add("exec.protocol", std::max(0.0, e.wall_ms - t.total()));
  return t;
}

std::string error_of(const json& answer, const std::string& op) {
  return answer.value("error", op + " failed without a message");
}

class ExecMethod final : public ExternalMethod {
 public:
  ExecMethod(std::vector<std::string> argv, std::map<std::string, std::string> params, double timeout_s)
      : argv_(std::move(argv)), params_(std::move(params)), timeout_s_(timeout_s), name_(join_command(argv_)) {
    auto child = std::make_unique<ChildProcess>(argv_);  // asks whether it is sequential; kept as worker 0
    const json created = create(*child);
    sequential_ = created.value("sequential", false);
    global_ = created.value("global", false);
    spare_ = std::move(child);
  }

  void begin_sequence(const SequenceInfo& info) override {
    info_ = info;
    const size_t n_workers = sequential_ || global_ ? 1 : size_t(std::max(1, info.threads));
    workers_.clear();
    for (size_t w = 0; w < n_workers; ++w) workers_.push_back(std::make_unique<Worker>());
    static std::atomic<unsigned> sequence_counter{0};
    folder_ = std::make_shared<FrameFolder>(
        handover_root() / ("rgbd-bench-exec-" + std::to_string(getpid()) + "-" + std::to_string(sequence_counter++)));
    for (size_t w = 0; w < n_workers; ++w) {
      std::lock_guard<std::mutex> lock(workers_[w]->mutex);
      start(w);  // errors here fail the cell: the method cannot run this sequence at all
    }
  }

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics&, StageTimes& times) const override {
    auto f = std::make_unique<ExecFrame>();
    f->index = frame.index;
    f->stamp = frame.stamp;
    f->folder = folder_;
    {
      ScopedStage handover(times, "exec.handover");
      const std::string base = (folder_->path / ("frame_" + std::to_string(frame.index))).string();
      if (frame.bgr.type() != CV_8UC3 || frame.depth.type() != CV_32FC1)
        throw InputError("exec method: frame " + std::to_string(frame.index) + " is not 8-bit BGR + float depth");
      f->colour = protocol::write_image(frame.bgr, base + ".bgr");
      f->depth = protocol::write_image(frame.depth, base + ".depth");
    }
    bool first = true;
    for (size_t w : owners(frame.index)) {
      Worker& worker = *workers_[w];
      std::lock_guard<std::mutex> lock(worker.mutex);
      const Exchange e = send_prepare(w, *f);
      if (!e.answer.value("ok", false)) throw InputError(error_of(e.answer, "prepare"));
      times.merge(request_times(e, first ? "" : "exec.boundary_prepare"));
      if (first) {
        f->keypoints = e.answer.value("keypoints", size_t(0));
        f->counts = protocol::named_from_json(e.answer.value("counts", json::object()));
      }
      first = false;
    }
    return f;
  }

  PairResult register_pair(const PreparedFrame& target, const PreparedFrame& source,
                           const PairContext& ctx) const override {
    const auto& t = frame_of(target);
    const auto& s = frame_of(source);
    const size_t w = worker_of(ctx.target_index);
    Worker& worker = *workers_[w];
    std::lock_guard<std::mutex> lock(worker.mutex);
    PairResult r;
    try {
      if (!worker.child) restart(w);
      for (const ExecFrame* f : {&t, &s})
        if (!worker.frames.count(f->index)) {
          const Exchange e = send_prepare(w, *f);
          if (!e.answer.value("ok", false)) throw InputError("late prepare: " + error_of(e.answer, "prepare"));
          r.times.merge(request_times(e, "exec.late_prepare"));
        }
      json request{{"op", "register_pair"}, {"target", t.index}, {"source", s.index}, {"seed", ctx.seed}};
      request["initial_guess"] = ctx.initial_guess ? protocol::to_json(*ctx.initial_guess) : json(nullptr);
      request["previous"] =
          ctx.previous ? json{{"T", protocol::to_json(ctx.previous->T_target_source)}, {"ok", ctx.previous->ok}}
                       : json(nullptr);
      const Exchange e = exchange(*worker.child, request, timeout_s_);
      read_pair_answer(e, r);
    } catch (const ChildError& e) {
      r.ok = false;
      r.failure = "worker " + std::to_string(w) + ": " + e.what();
      drop(worker);  // a fresh child at the next request
    } catch (const std::exception& e) {
      r.ok = false;
      r.failure = "worker " + std::to_string(w) + ": " + plain_message(e.what());
      drop(worker);  // its stream may be out of step: start over
    }
    return r;
  }

  std::optional<ChildUsage> child_usage() const override {
    ChildUsage u;
    for (const auto& w : workers_) {
      std::lock_guard<std::mutex> lock(w->mutex);
      double peak = w->retired_peak_mib, cpu = w->retired_cpu_ms;
      if (w->child) peak = std::max(peak, w->child->peak_rss_mib()), cpu += w->child->cpu_ms();
      u.peak_rss_mib += peak;
      u.cpu_s += cpu / 1000.0;
      u.processes += w->started;
    }
    return u;
  }

  bool sequential() const override { return sequential_; }
  bool contiguous_chunks() const override { return true; }
  bool has_global_step() const override { return global_; }

  std::optional<GlobalResult> optimise(const SequenceContext& sc) const override {
    if (!global_) return std::nullopt;
    Worker& worker = *workers_.at(0);
    std::lock_guard<std::mutex> lock(worker.mutex);
    if (!worker.child || worker.restarted)
      throw InputError(
          "exec method: the worker was restarted during the sequence, so its pair state for the "
          "global step is lost");
    json request{{"op", "optimise"}, {"seed", sc.seed}, {"frames", json::array()}, {"chained", json::array()}};
    for (const auto* f : sc.frames) request["frames"].push_back(frame_of(*f).index);
    for (const auto& T : sc.chained) request["chained"].push_back(protocol::to_json(T));
    try {
      const Exchange e = exchange(*worker.child, request, timeout_s_);
      if (!e.answer.value("ok", false)) throw InputError(error_of(e.answer, "optimise"));
      if (!e.answer.contains("poses") || e.answer["poses"].is_null()) return std::nullopt;
      GlobalResult g;
      for (const auto& p : e.answer["poses"]) g.poses.push_back(protocol::pose_from_json(p, "optimise"));
      g.counts = protocol::named_from_json(e.answer.value("counts", json::object()));
      g.times = request_times(e);
      return g;
    } catch (const ChildError& e) {
      drop(worker);
      throw InputError(std::string("exec method: optimise: ") + e.what());
    }
  }

 private:
  struct Worker {
    std::mutex mutex;
    std::unique_ptr<ChildProcess> child;
    std::set<size_t> frames;  ///< frame indices this child has prepared
    bool restarted = false;
    size_t started = 0;                               ///< children this worker started for the sequence
    double retired_peak_mib = 0, retired_cpu_ms = 0;  ///< of its children that are gone
  };

  static const ExecFrame& frame_of(const PreparedFrame& f) {
    const auto* e = dynamic_cast<const ExecFrame*>(&f);
    if (!e) throw InputError("exec method given a frame another method prepared");
    return *e;
  }

  json create(ChildProcess& child) const {
    json params = json::object();
    for (const auto& [k, v] : params_) params[k] = v;
    const Exchange e = exchange(child, json{{"op", "create"}, {"params", params}}, timeout_s_);
    if (!e.answer.value("ok", false))
      throw ConfigError("exec method '" + name_ + "': create: " + error_of(e.answer, "create"));
    return e.answer;
  }

  /// A fresh child for worker w: create, then begin_sequence. Caller holds the worker's lock.
  void start(size_t w) const {
    Worker& worker = *workers_[w];
    if (!worker.child && spare_ && w == 0)
      worker.child = std::move(spare_);
    else if (!worker.child) {
      worker.child = std::make_unique<ChildProcess>(argv_);
      create(*worker.child);
    }
    ++worker.started;
    worker.frames.clear();
    json request{{"op", "begin_sequence"},
                 {"name", info_.name},
                 {"root", info_.root},
                 {"frames", info_.frames},
                 {"landmark_library", info_.landmark_library},
                 {"intrinsics", protocol::to_json(info_.intrinsics)},
                 {"worker", w},
                 {"workers", workers_.size()}};
    const Exchange e = exchange(*worker.child, request, timeout_s_);
    if (!e.answer.value("ok", false))
      throw InputError("exec method '" + name_ + "': begin_sequence: " + error_of(e.answer, "begin_sequence"));
  }

  static void drop(Worker& worker) {
    if (worker.child) {
      worker.child->kill();  // reaped: its final peak and CPU time are known
      worker.retired_peak_mib = std::max(worker.retired_peak_mib, worker.child->peak_rss_mib());
      worker.retired_cpu_ms += worker.child->cpu_ms();
    }
    worker.child.reset();
    worker.frames.clear();
  }
  void restart(size_t w) const {
    start(w);
    workers_[w]->restarted = true;
  }

  /// Prepares f in worker w (restarting a dead child first). Caller holds the worker's lock.
  Exchange send_prepare(size_t w, const ExecFrame& f) const {
    Worker& worker = *workers_[w];
    if (!worker.child) restart(w);
    json request{{"op", "prepare"}, {"frame", f.index}, {"stamp", f.stamp}, {"colour", f.colour}, {"depth", f.depth}};
    try {
      Exchange e = exchange(*worker.child, request, timeout_s_);
      if (e.answer.value("ok", false)) worker.frames.insert(f.index);
      return e;
    } catch (const ChildError& e) {
      drop(worker);
      throw InputError("worker " + std::to_string(w) + ": " + e.what());
    } catch (const InputError&) {
      drop(worker);
      throw;
    }
  }

  void read_pair_answer(const Exchange& e, PairResult& r) const {
    const json& a = e.answer;
    r.times.merge(request_times(e));
    r.counts = protocol::named_from_json(a.value("counts", json::object()));
    if (!a.value("ok", false)) {
      r.ok = false;
      r.failure = a.value("failure", a.value("error", std::string("the method reported failure")));
      return;
    }
    if (!a.contains("T")) throw InputError("answer to register_pair has no \"T\"");
    r.T_target_source = protocol::pose_from_json(a["T"], "register_pair");
    if (const std::string why = protocol::rigidity_error(r.T_target_source); !why.empty()) {
      r.ok = false;
      r.failure = why;
      r.T_target_source = Pose::Identity();
      return;
    }
    r.ok = true;
    r.matches = a.value("matches", 0);
    r.inliers = a.value("inliers", 0);
    if (a.contains("fitness") && a["fitness"].is_number()) r.fitness = a["fitness"];
    for (const auto& c : a.value("correspondences", json::array()))
      if (c.is_array() && c.size() == 6)
        r.correspondences.emplace_back(Eigen::Vector3d(c[0], c[1], c[2]), Eigen::Vector3d(c[3], c[4], c[5]));
  }

  /// Worker of the pair whose target is frame `target`: the chunk of the n - 1 pairs that holds it.
  size_t worker_of(size_t target) const {
    const size_t pairs = info_.frames > 1 ? info_.frames - 1 : 1;
    for (size_t w = 0; w < workers_.size(); ++w)
      if (target < contiguous_chunk(pairs, workers_.size(), w).second) return w;
    return workers_.size() - 1;
  }
  /// Workers whose chunk needs frame i: its pairs' targets, and the frame after the last one.
  std::vector<size_t> owners(size_t i) const {
    const size_t pairs = info_.frames > 1 ? info_.frames - 1 : 1;
    std::vector<size_t> out;
    for (size_t w = 0; w < workers_.size(); ++w) {
      const auto [begin, end] = contiguous_chunk(pairs, workers_.size(), w);
      if (begin < end && i >= begin && i <= end) out.push_back(w);
    }
    if (out.empty()) out.push_back(worker_of(i));
    return out;
  }

  std::vector<std::string> argv_;
  std::map<std::string, std::string> params_;  ///< the child's parameters (the exec.* ones removed)
  double timeout_s_;
  std::string name_;
  bool sequential_ = false, global_ = false;
  mutable std::unique_ptr<ChildProcess> spare_;  ///< the child create() asked, reused as worker 0
  SequenceInfo info_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::shared_ptr<FrameFolder> folder_;
};

}  // namespace

MethodInfo exec_method_info(const std::string& command) {
  const std::vector<std::string> argv = split_command(command);
  json d;
  try {
    ChildProcess child(argv);
    const Exchange e = exchange(child, json{{"op", "describe"}, {"protocol", protocol::kVersion}}, kDefaultTimeout);
    d = e.answer;
  } catch (const std::exception& e) {
    throw ConfigError("exec method '" + command + "': describe: " + plain_message(e.what()));
  }
  if (!d.value("ok", false)) throw ConfigError("exec method '" + command + "': describe: " + error_of(d, "describe"));
  if (d.value("protocol", 0) != protocol::kVersion)
    throw ConfigError("exec method '" + command + "' speaks protocol version " +
                      std::to_string(d.value("protocol", 0)) + "; this rgbd-bench speaks version " +
                      std::to_string(protocol::kVersion));
  MethodInfo info;
  info.key = kExecPrefix + command;
  const std::string name = d.value("name", argv.front());
  info.summary = d.value("summary", "") + " (exec " + name + ")";
  info.paper = d.value("paper", "");
  for (const auto& p : d.value("params", json::array())) info.params.push_back(protocol::param_from_json(p, name));
  ParamSpec timeout;
  timeout.name = kTimeoutParam;
  timeout.type = ParamSpec::Type::Double;
  timeout.default_value = default_string(kDefaultTimeout);
  timeout.help =
      "the harness's limit per request (s): a child that takes longer is killed, that frame or pair fails, "
      "and a fresh child takes over";
  timeout.range = Range::above(0);
  timeout.tuned_on = tuned::kDesign;
  info.params.push_back(timeout);
  info.make = [argv, key = info.key, specs = info.params](const RawParams& given) {
    RawParams child = resolve_params(key, specs, given);
    const double timeout_s = std::stod(child.at(kTimeoutParam));
    child.erase(kTimeoutParam);
    return std::make_unique<ExecMethod>(argv, child, timeout_s);
  };
  return info;
}

}  // namespace rgbd
