#pragma once
// The plug-in side of rgbd_bench_plugin.h for a C++ author: a method written against the same
// RegistrationMethod interface as an in-tree one (harness/method/method.hpp, with the parameters() and
// the MethodAbout, or static kKey, kSummary and kPaper, that `Registry::add<M>()` needs) is exported
// from a shared library
// with one line in one of its .cpp files:
//
//   RGBD_BENCH_PLUGIN(MyMethod)
//
// and run with `rgbd-bench run --method plugin:libmy_method.so` (docs/external-methods.md). Header-only,
// so it is compiled by the plug-in's own compiler; only the C structs cross into the host.
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "harness/core/eigen_kernels.hpp"
#include "harness/method/method.hpp"
#include "harness/method/params.hpp"
#include "harness/method/plugin/convert.hpp"

namespace rgbd::plugin {

template <class M>
struct Export {
  struct Method {
    std::unique_ptr<RegistrationMethod> method;
  };
  struct Frame {
    std::unique_ptr<PreparedFrame> frame;
    CountArray counts;
    TimeArray times;
  };
  struct Pair {
    PairResult result;
    std::string failure;
    CountArray counts;
    TimeArray times;
    std::vector<double> correspondences;
  };
  struct Global {
    std::vector<double> poses;
    CountArray counts;
    TimeArray times;
  };

  /// Runs `body`, turning any exception into a status and a message the host reads.
  template <class Body>
  static int guarded(const char** error, Body&& body) {
    static thread_local std::string message;
    try {
      body();
      return 0;
    } catch (const std::exception& e) {
      message = e.what();
    } catch (...) {
      message = "unknown exception";
    }
    if (error) *error = message.c_str();
    return 1;
  }

  static const rgbd_method_description* describe() {
    static const ParamArray params(M::parameters().specs());
    static const MethodAbout about = method_about<M>();
    static const rgbd_method_description d{about.key.c_str(), about.summary.c_str(), about.paper.c_str(),
                                           params.items.size(), params.items.data()};
    return &d;
  }

  static int create(size_t n, const char* const* names, const char* const* values, rgbd_method** out,
                    const char** error) {
    return guarded(error, [&] {
      pin_eigen_cache_sizes();  // this library's Eigen too, if its blocking state is not the host's
      RawParams given;
      for (size_t i = 0; i < n; ++i) given[names[i]] = values[i];
      auto m = std::make_unique<Method>();
      m->method = std::make_unique<M>(M::parameters().build(given));
      *out = reinterpret_cast<rgbd_method*>(m.release());
    });
  }
  static void destroy(rgbd_method* m) { delete reinterpret_cast<Method*>(m); }
  static int32_t sequential(const rgbd_method* m) { return of(m).sequential() ? 1 : 0; }
  static int32_t has_global_step(const rgbd_method*) { return implements_global_step<M>() ? 1 : 0; }
  static const RegistrationMethod& of(const rgbd_method* m) { return *reinterpret_cast<const Method*>(m)->method; }

  static int begin_sequence(rgbd_method* m, const rgbd_sequence_info* c, const char** error) {
    return guarded(error, [&] {
      SequenceInfo info;
      info.name = c->name ? c->name : "";
      info.root = c->root ? c->root : "";
      info.intrinsics = from_c(c->intrinsics);
      info.frames = c->frames;
      info.landmark_library = c->landmark_library ? c->landmark_library : "";
      reinterpret_cast<Method*>(m)->method->begin_sequence(info);
    });
  }

  /// A caller-owned buffer as a cv::Mat header (no copy); the method sees it const.
  static cv::Mat view(const rgbd_image& im, int type) {
    if (!im.data || im.width <= 0 || im.height <= 0) return cv::Mat();
    return cv::Mat(im.height, im.width, type, const_cast<void*>(im.data), size_t(im.stride_bytes));
  }

  static int prepare(const rgbd_method* m, const rgbd_frame* f, const rgbd_intrinsics* K, rgbd_prepared** out,
                     rgbd_frame_summary* summary, const char** error) {
    return guarded(error, [&] {
      RgbdFrame frame;
      frame.stamp = f->stamp;
      frame.index = f->index;
      frame.bgr = view(f->colour, CV_8UC3);
      frame.depth = view(f->depth, CV_32FC1);
      StageTimes times;
      auto p = std::make_unique<Frame>();
      p->frame = of(m).prepare(frame, from_c(*K), times);
      if (!p->frame) throw InputError("method returned no prepared frame");
      p->counts.assign(p->frame->counts);
      p->times.assign(times.ms);
      *summary = rgbd_frame_summary{p->frame->keypoints, p->counts.items.size(), p->counts.items.data(),
                                    p->times.items.size(), p->times.items.data()};
      *out = reinterpret_cast<rgbd_prepared*>(p.release());
    });
  }
  static void release_frame(rgbd_prepared* p) { delete reinterpret_cast<Frame*>(p); }
  static const PreparedFrame& frame_of(const rgbd_prepared* p) { return *reinterpret_cast<const Frame*>(p)->frame; }

  static int register_pair(const rgbd_method* m, const rgbd_prepared* target, const rgbd_prepared* source,
                           const rgbd_pair_context* c, rgbd_pair** out, rgbd_pair_summary* s, const char** error) {
    return guarded(error, [&] {
      const Intrinsics K = from_c(*c->intrinsics);
      PairContext ctx;
      ctx.target_index = c->target_index;
      ctx.source_index = c->source_index;
      ctx.seed = c->seed;
      ctx.intrinsics = &K;
      if (c->has_initial_guess) ctx.initial_guess = from_c(c->initial_guess);
      if (c->previous) ctx.previous = &reinterpret_cast<const Pair*>(c->previous)->result;
      auto p = std::make_unique<Pair>();
      p->result = of(m).register_pair(frame_of(target), frame_of(source), ctx);
      const PairResult& r = p->result;
      p->counts.assign(r.counts);
      p->times.assign(r.times.ms);
      for (const auto& [src, dst] : r.correspondences)
        p->correspondences.insert(p->correspondences.end(), {src.x(), src.y(), src.z(), dst.x(), dst.y(), dst.z()});
      *s = rgbd_pair_summary{};
      to_c(r.T_target_source, s->T_target_source);
      s->ok = r.ok ? 1 : 0;
      s->failure = r.failure.c_str();
      s->matches = r.matches, s->inliers = r.inliers, s->fitness = r.fitness;
      s->n_counts = p->counts.items.size(), s->counts = p->counts.items.data();
      s->n_times = p->times.items.size(), s->times = p->times.items.data();
      s->n_correspondences = r.correspondences.size(), s->correspondences = p->correspondences.data();
      *out = reinterpret_cast<rgbd_pair*>(p.release());
    });
  }
  static void release_pair(rgbd_pair* p) { delete reinterpret_cast<Pair*>(p); }

  static int optimise(const rgbd_method* m, const rgbd_sequence_context* c, rgbd_global** out, rgbd_global_summary* s,
                      const char** error) {
    return guarded(error, [&] {
      const Intrinsics K = from_c(*c->intrinsics);
      SequenceContext sc;
      for (size_t i = 0; i < c->n_frames; ++i) sc.frames.push_back(&frame_of(c->frames[i]));
      for (size_t i = 0; i < c->n_pairs; ++i) sc.pairs.push_back(&reinterpret_cast<const Pair*>(c->pairs[i])->result);
      for (size_t i = 0; i < c->n_frames; ++i) sc.chained.push_back(from_c(c->chained + 16 * i));
      sc.seed = c->seed;
      sc.intrinsics = &K;
      auto g = std::make_unique<Global>();
      *s = rgbd_global_summary{};
      if (const auto r = of(m).optimise(sc)) {
        g->poses.resize(16 * r->poses.size());
        for (size_t i = 0; i < r->poses.size(); ++i) to_c(r->poses[i], g->poses.data() + 16 * i);
        g->counts.assign(r->counts);
        g->times.assign(r->times.ms);
        *s = rgbd_global_summary{1,
                                 r->poses.size(),
                                 g->poses.data(),
                                 g->counts.items.size(),
                                 g->counts.items.data(),
                                 g->times.items.size(),
                                 g->times.items.data()};
      }
      *out = reinterpret_cast<rgbd_global*>(g.release());
    });
  }
  static void release_global(rgbd_global* g) { delete reinterpret_cast<Global*>(g); }

  static const rgbd_plugin_api* api() {
    static const rgbd_plugin_api table{RGBD_BENCH_PLUGIN_ABI_VERSION,
                                       sizeof(rgbd_plugin_api),
                                       &describe,
                                       &create,
                                       &destroy,
                                       &sequential,
                                       &has_global_step,
                                       &begin_sequence,
                                       &prepare,
                                       &release_frame,
                                       &register_pair,
                                       &release_pair,
                                       &optimise,
                                       &release_global};
    return &table;
  }
};

}  // namespace rgbd::plugin

/// Exports method class M as this shared library's rgbd-bench plug-in (one per library).
#define RGBD_BENCH_PLUGIN(M)                                                                           \
  extern "C" __attribute__((visibility("default"))) const rgbd_plugin_api* rgbd_bench_plugin_entry() { \
    return ::rgbd::plugin::Export<M>::api();                                                           \
  }
