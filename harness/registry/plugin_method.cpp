#include "harness/registry/plugin_method.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "harness/core/error.hpp"
#include "harness/method/plugin/convert.hpp"
#include "harness/registry/external_method.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

using plugin::from_c;
using plugin::to_c;

/// A loaded library: its path (for messages) and its function table. Never dlclose'd: a prepared frame or
/// a thread-local of the plug-in may outlive every method object, and its code must stay mapped.
struct PluginLibrary {
  std::string path;
  const rgbd_plugin_api* api = nullptr;
  const rgbd_method_description* description = nullptr;
};

std::string supported_versions() {
  std::string s;
  for (unsigned v : kSupportedPluginAbi) s += (s.empty() ? "" : ", ") + std::to_string(v);
  return s;
}

std::shared_ptr<const PluginLibrary> open_library(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError("plug-in '" + path + "': no such file");
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) throw ConfigError("plug-in '" + path + "': cannot load: " + plain_message(dlerror()));
  auto entry = reinterpret_cast<rgbd_bench_plugin_entry_fn>(dlsym(handle, RGBD_BENCH_PLUGIN_ENTRY_NAME));
  if (!entry)
    throw ConfigError("plug-in '" + path + "': exports no " + RGBD_BENCH_PLUGIN_ENTRY_NAME +
                      " (build it with RGBD_BENCH_PLUGIN(YourMethod) from harness/method/plugin/export.hpp)");
  auto lib = std::make_shared<PluginLibrary>();
  lib->path = path;
  lib->api = entry();
  if (!lib->api) throw ConfigError("plug-in '" + path + "': its entry returned no function table");
  const unsigned v = lib->api->abi_version;
  if (std::find(std::begin(kSupportedPluginAbi), std::end(kSupportedPluginAbi), v) == std::end(kSupportedPluginAbi))
    throw ConfigError("plug-in '" + path + "' has plug-in ABI version " + std::to_string(v) +
                      "; this rgbd-bench supports version " + supported_versions() +
                      ": rebuild it against this release");
  if (lib->api->struct_size < sizeof(rgbd_plugin_api))
    throw ConfigError("plug-in '" + path + "': its function table is shorter than ABI version " + std::to_string(v) +
                      " defines");
  lib->description = lib->api->describe();
  if (!lib->description || !lib->description->name)
    throw ConfigError("plug-in '" + path + "': describe() returned no name");
  return lib;
}

std::string message(const PluginLibrary& lib, const char* call, const char* error) {
  return "plug-in " + std::string(lib.description->name) + " (" + lib.path + "): " + call + ": " +
         plain_message(error ? error : "failed without a message");
}

struct PluginFrame : PreparedFrame {
  std::shared_ptr<const PluginLibrary> lib;
  rgbd_prepared* handle = nullptr;
  ~PluginFrame() override {
    if (handle) lib->api->release_frame(handle);
  }
};

/// The plug-in's pair object rides in PairResult::payload, so it lives as long as the runner keeps the
/// result: the next pair's `previous` and optimise() read it.
struct PluginPair : PairPayload {
  std::shared_ptr<const PluginLibrary> lib;
  rgbd_pair* handle = nullptr;
  ~PluginPair() override {
    if (handle) lib->api->release_pair(handle);
  }
};

rgbd_image image_view(const cv::Mat& m, rgbd_image_type type) {
  rgbd_image im{};
  im.type = type;
  if (m.empty()) return im;
  im.width = m.cols, im.height = m.rows;
  im.stride_bytes = int64_t(m.step[0]);
  im.data = m.data;
  return im;
}

class PluginMethod final : public ExternalMethod {
 public:
  /// `params`: every declared name with its value as text (the plug-in ABI sends text; its table parses it).
  PluginMethod(std::shared_ptr<const PluginLibrary> lib, const RawParams& params) : lib_(std::move(lib)) {
    std::vector<const char*> names, values;
    for (const auto& [k, v] : params) names.push_back(k.c_str()), values.push_back(v.c_str());
    const char* error = nullptr;
    if (lib_->api->create(names.size(), names.data(), values.data(), &handle_, &error) != 0 || !handle_)
      throw ConfigError(message(*lib_, "create", error));
  }
  ~PluginMethod() override {
    if (handle_) lib_->api->destroy(handle_);
  }

  void begin_sequence(const SequenceInfo& info) override {
    rgbd_sequence_info c{info.name.c_str(), info.root.c_str(), to_c(info.intrinsics), info.frames,
                         info.landmark_library.c_str()};
    const char* error = nullptr;
    if (lib_->api->begin_sequence(handle_, &c, &error) != 0) throw InputError(message(*lib_, "begin_sequence", error));
  }

  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame& frame, const Intrinsics& K,
                                         StageTimes& times) const override {
    const cv::Mat bgr = frame.bgr.type() == CV_8UC3 || frame.bgr.empty() ? frame.bgr : cv::Mat();
    const cv::Mat depth = frame.depth.type() == CV_32FC1 || frame.depth.empty() ? frame.depth : cv::Mat();
    const rgbd_frame f{frame.stamp, frame.index, image_view(bgr, RGBD_IMAGE_BGR8),
                       image_view(depth, RGBD_IMAGE_DEPTH_F32)};
    const rgbd_intrinsics cK = to_c(K);
    auto out = std::make_unique<PluginFrame>();
    out->lib = lib_;
    rgbd_frame_summary s{};
    const char* error = nullptr;
    if (lib_->api->prepare(handle_, &f, &cK, &out->handle, &s, &error) != 0)
      throw InputError(message(*lib_, "prepare", error));
    out->keypoints = s.keypoints;
    out->counts = plugin::counts_from_c(s.n_counts, s.counts);
    times.merge(plugin::times_from_c(s.n_times, s.times));
    return out;
  }

  PairResult register_pair(const PreparedFrame& target, const PreparedFrame& source,
                           const PairContext& ctx) const override {
    const rgbd_intrinsics cK = to_c(*ctx.intrinsics);
    rgbd_pair_context c{};
    c.target_index = ctx.target_index, c.source_index = ctx.source_index, c.seed = ctx.seed;
    c.intrinsics = &cK;
    if (ctx.initial_guess) c.has_initial_guess = 1, to_c(*ctx.initial_guess, c.initial_guess);
    if (ctx.previous && ctx.previous->payload)
      if (const auto* prev = dynamic_cast<const PluginPair*>(ctx.previous->payload.get())) c.previous = prev->handle;
    auto payload = std::make_shared<PluginPair>();
    payload->lib = lib_;
    rgbd_pair_summary s{};
    const char* error = nullptr;
    PairResult r;
    if (lib_->api->register_pair(handle_, frame(target), frame(source), &c, &payload->handle, &s, &error) != 0) {
      r.failure = message(*lib_, "register_pair", error);
      return r;
    }
    r.T_target_source = from_c(s.T_target_source);
    r.ok = s.ok != 0;
    r.failure = s.failure ? s.failure : "";
    r.matches = s.matches, r.inliers = s.inliers, r.fitness = s.fitness;
    r.counts = plugin::counts_from_c(s.n_counts, s.counts);
    r.times = plugin::times_from_c(s.n_times, s.times);
    for (size_t i = 0; i < s.n_correspondences; ++i) {
      const double* p = s.correspondences + 6 * i;
      r.correspondences.emplace_back(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(p[3], p[4], p[5]));
    }
    r.payload = std::move(payload);
    return r;
  }

  bool sequential() const override { return lib_->api->sequential(handle_) != 0; }
  bool has_global_step() const override { return lib_->api->has_global_step(handle_) != 0; }

  std::optional<GlobalResult> optimise(const SequenceContext& sc) const override {
    std::vector<const rgbd_prepared*> frames;
    for (const auto* f : sc.frames) frames.push_back(frame(*f));
    std::vector<const rgbd_pair*> pairs;
    for (const auto* p : sc.pairs) {
      const auto* pp = p->payload ? dynamic_cast<const PluginPair*>(p->payload.get()) : nullptr;
      if (!pp || !pp->handle) return std::nullopt;  // a failed pair has no plug-in object: keep the chain
      pairs.push_back(pp->handle);
    }
    std::vector<double> chained(16 * sc.chained.size());
    for (size_t i = 0; i < sc.chained.size(); ++i) to_c(sc.chained[i], chained.data() + 16 * i);
    const rgbd_intrinsics cK = to_c(*sc.intrinsics);
    const rgbd_sequence_context c{frames.size(),  frames.data(), pairs.size(), pairs.data(),
                                  chained.data(), sc.seed,       &cK};
    rgbd_global* handle = nullptr;
    rgbd_global_summary s{};
    const char* error = nullptr;
    if (lib_->api->optimise(handle_, &c, &handle, &s, &error) != 0) throw InputError(message(*lib_, "optimise", error));
    std::optional<GlobalResult> out;
    if (s.has_result) {
      out.emplace();
      for (size_t i = 0; i < s.n_poses; ++i) out->poses.push_back(from_c(s.poses + 16 * i));
      out->counts = plugin::counts_from_c(s.n_counts, s.counts);
      out->times = plugin::times_from_c(s.n_times, s.times);
    }
    if (handle) lib_->api->release_global(handle);
    return out;
  }

 private:
  static const rgbd_prepared* frame(const PreparedFrame& f) {
    const auto* p = dynamic_cast<const PluginFrame*>(&f);
    if (!p) throw InputError("plug-in method given a frame another method prepared");
    return p->handle;
  }

  std::shared_ptr<const PluginLibrary> lib_;
  rgbd_method* handle_ = nullptr;
};

}  // namespace

MethodInfo load_plugin_method(const std::string& path) {
  auto lib = open_library(path);
  const rgbd_method_description& d = *lib->description;
  MethodInfo info;
  info.key = kPluginPrefix + path;
  info.summary = std::string(d.summary ? d.summary : "") + " (plug-in " + d.name + ")";
  info.paper = d.paper ? d.paper : "";
  for (size_t i = 0; i < d.n_params; ++i) info.params.push_back(plugin::spec_from_c(d.params[i], d.name));
  info.make = [lib, key = info.key, specs = info.params](const RawParams& p) {
    return std::make_unique<PluginMethod>(lib, resolve_params(key, specs, p));
  };
  return info;
}

}  // namespace rgbd
