/* rgbd_bench_plugin.h: the C ABI of an rgbd-bench method built outside the tree as a shared library.
 *
 * Why C: a plug-in may be built with another compiler or standard library than rgbd-bench, so nothing
 * C++ crosses this boundary (no std::string, no exceptions, no virtual calls). The header carries the
 * whole method interface of harness/method/method.hpp: describe (name, paper, parameter table),
 * create / destroy, sequential or not, begin_sequence, prepare, register_pair (with the pair's seed,
 * initial guess and previous result), optimise (the global step), and a release call for everything the
 * plug-in allocates. A C++ author does not write these by hand: harness/method/plugin/export.hpp adapts
 * a RegistrationMethod and exports it with one macro (docs/external-methods.md).
 *
 * Conventions: poses are 4x4 row-major doubles, T_target_source maps points of the source (later) frame
 * into the target (earlier) frame. Images are caller-owned, valid for the call only. Strings and arrays a
 * plug-in returns stay valid until the object they belong to is released (frame, pair, global result),
 * or for the description, until the library is unloaded. Every call that can fail returns 0 on success,
 * else non-zero with *error pointing to a message the plug-in keeps until its next call on that thread.
 * prepare and register_pair are called from several threads at once and must be thread-safe.
 * A plug-in never sees ground truth: nothing here carries it. */
#ifndef RGBD_BENCH_PLUGIN_H
#define RGBD_BENCH_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised when a struct or call changes in a way an older host or plug-in could misread. */
#define RGBD_BENCH_PLUGIN_ABI_VERSION 1u

typedef enum { RGBD_IMAGE_BGR8 = 1, RGBD_IMAGE_DEPTH_F32 = 2 } rgbd_image_type;

typedef struct {
  int32_t width, height;
  int32_t type;         /* rgbd_image_type: BGR8 = 3 x uint8 per pixel (OpenCV order), DEPTH_F32 = metres, 0 invalid */
  int64_t stride_bytes; /* bytes from one row to the next */
  const void* data;
} rgbd_image;

typedef struct {
  double fx, fy, cx, cy;
  double distortion[5]; /* k1 k2 p1 p2 k3; the frames are not undistorted */
  double depth_scale;   /* raw depth units per metre of the recording (TUM 5000); depth arrives in metres */
  int32_t width, height;
  const char* name;
} rgbd_intrinsics;

typedef struct {
  const char* name;          /* as configs spell it */
  const char* type;          /* "int", "double", "bool", "string", "list" (comma-separated numbers) */
  const char* default_value; /* as text */
  const char* help;
  const char* choices;  /* a string parameter's allowed values, comma-separated; "" = any */
  double lo, hi;        /* numeric bounds (-inf / +inf = none) */
  int32_t lo_open;      /* 1: > lo, 0: >= lo */
  const char* tuned_on; /* provenance of the default: "paper", "library default", "design", "tune" */
} rgbd_param_spec;

typedef struct {
  const char* name;    /* the method's key in results */
  const char* summary; /* one line */
  const char* paper;   /* what it implements */
  size_t n_params;
  const rgbd_param_spec* params;
} rgbd_method_description;

typedef struct {
  const char* name; /* dataset name */
  const char* root; /* dataset folder */
  rgbd_intrinsics intrinsics;
  size_t frames;
  const char* landmark_library; /* "" if none */
} rgbd_sequence_info;

typedef struct {
  double stamp;
  size_t index; /* position in the sequence the runner prepares */
  rgbd_image colour, depth;
} rgbd_frame;

typedef struct {
  const char* name;
  double value;
} rgbd_count; /* a diagnostic count */
typedef struct {
  const char* stage;
  double ms;
} rgbd_stage_time; /* milliseconds per named stage */

typedef struct rgbd_method rgbd_method;     /* the plug-in's method instance */
typedef struct rgbd_prepared rgbd_prepared; /* a prepared frame */
typedef struct rgbd_pair rgbd_pair;         /* a pair result, kept for optimise() */
typedef struct rgbd_global rgbd_global;     /* a global step's result */

typedef struct {
  size_t keypoints;
  size_t n_counts;
  const rgbd_count* counts;
  size_t n_times;
  const rgbd_stage_time* times;
} rgbd_frame_summary;

typedef struct {
  size_t target_index, source_index;
  uint64_t seed; /* from the experiment seed and the pair, never the thread */
  const rgbd_intrinsics* intrinsics;
  int32_t has_initial_guess; /* the pairwise perturbation benchmark's start, T_target_source */
  double initial_guess[16];
  const rgbd_pair* previous; /* sequential methods: the previous pair; else NULL */
} rgbd_pair_context;

typedef struct {
  double T_target_source[16];
  int32_t ok;
  const char* failure; /* why not, when !ok */
  int32_t matches, inliers;
  double fitness; /* inlier RMSE in metres, NaN if none */
  size_t n_counts;
  const rgbd_count* counts;
  size_t n_times;
  const rgbd_stage_time* times;
  size_t n_correspondences;
  const double* correspondences; /* 6 per: source xyz, target xyz (metres) */
} rgbd_pair_summary;

typedef struct {
  size_t n_frames;
  const rgbd_prepared* const* frames;
  size_t n_pairs; /* pair k joins frames k and k + 1 */
  const rgbd_pair* const* pairs;
  const double* chained; /* 16 per frame: world poses from chaining the pairs */
  uint64_t seed;
  const rgbd_intrinsics* intrinsics;
} rgbd_sequence_context;

typedef struct {
  int32_t has_result; /* 0: keep the chained poses */
  size_t n_poses;
  const double* poses; /* 16 per frame */
  size_t n_counts;
  const rgbd_count* counts;
  size_t n_times;
  const rgbd_stage_time* times;
} rgbd_global_summary;

typedef struct rgbd_plugin_api {
  uint32_t abi_version; /* RGBD_BENCH_PLUGIN_ABI_VERSION the plug-in was built with; read first */
  uint32_t struct_size; /* sizeof(rgbd_plugin_api) */
  const rgbd_method_description* (*describe)(void);
  /* values: every parameter of the description, validated by the host against its table */
  int (*create)(size_t n, const char* const* names, const char* const* values, rgbd_method** out, const char** error);
  void (*destroy)(rgbd_method*);
  /* 1: pairs in order on one thread, each seeing the previous result (may depend on the parameters) */
  int32_t (*sequential)(const rgbd_method*);
  /* 1: optimise() revises poses (a global step needing every pair); 0: it always keeps the chain */
  int32_t (*has_global_step)(const rgbd_method*);
  int (*begin_sequence)(rgbd_method*, const rgbd_sequence_info*, const char** error);
  int (*prepare)(const rgbd_method*, const rgbd_frame*, const rgbd_intrinsics*, rgbd_prepared** out,
                 rgbd_frame_summary* summary, const char** error);
  void (*release_frame)(rgbd_prepared*);
  int (*register_pair)(const rgbd_method*, const rgbd_prepared* target, const rgbd_prepared* source,
                       const rgbd_pair_context*, rgbd_pair** out, rgbd_pair_summary* summary, const char** error);
  void (*release_pair)(rgbd_pair*);
  int (*optimise)(const rgbd_method*, const rgbd_sequence_context*, rgbd_global** out, rgbd_global_summary* summary,
                  const char** error);
  void (*release_global)(rgbd_global*);
} rgbd_plugin_api;

/* The one symbol a plug-in exports. */
#define RGBD_BENCH_PLUGIN_ENTRY_NAME "rgbd_bench_plugin_entry"
typedef const rgbd_plugin_api* (*rgbd_bench_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif
#endif
