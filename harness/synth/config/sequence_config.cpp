#include "harness/synth/config/sequence_config.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace rgbd::synth {
namespace {

/// FNV-1a of a file's bytes as 16 hex digits, "unreadable" if it cannot be read (the render then fails
/// with the loader's reason). Puts a mesh file's contents, not only its path, in the description, so an
/// edited mesh at the same path is rendered again instead of reusing the old folder.
std::string file_fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "unreadable";
  uint64_t h = 1469598103934665603ULL;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) h = (h ^ uint8_t(buf[i])) * 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace

std::string resolved_sensor(const SequenceConfig& c) {
  if (c.sensor != "auto") return c.sensor;
  return c.scene.rfind("room-", 0) == 0 ? "gaussian" : "kinect";
}

std::string describe(const SequenceConfig& c) {
  std::ostringstream s;
  s << "scene=" << c.scene << " trajectory=" << c.trajectory << " frames=" << c.frames << " fps=" << c.fps
    << " seed=" << c.seed << " lighting=" << c.lighting << " noise=" << (c.noise ? 1 : 0) << " boxes=" << c.boxes
    << " landmarks=" << c.landmarks << " free_boxes=" << c.free_boxes;
  if (c.landmark_height != 1.6) s << " landmark_height=" << c.landmark_height;  // older folders keep their names
  if (c.render_every != 1) s << " render_every=" << c.render_every;
  const std::string sensor = resolved_sensor(c);
  if (sensor == "gaussian") {  // the original generator's description, so its folders stay valid
    s << " generator=2";
    return s.str();
  }
  s << " sensor=" << sensor;
  // The file named, not the textures it names (an edited texture alone still needs a new folder).
  if (c.scene.rfind("mesh:", 0) == 0) s << " mesh_fnv1a=" << file_fingerprint(c.scene.substr(5));
  const std::string options = describe_kinect(c.kinect);
  if (!options.empty()) s << " " << options;
  // 3: the first Kinect model; 4: foreground fattening on by default (a folder of 3 has sharper edges);
  // 5: the desk's print, keyboard and carpet, optics and the Bayer mosaic; 6: the axial noise without the
  // quantisation's share, the lateral jitter moving edges only, print turned with its sheet, cables kept on
  // the desk top; 7: the desk path's gaze no longer held on the desk (only that path changed, so the
  // others keep 6 and their folders); 8: the desk path's eye 0.8 m from the desk, not 1 m, and its gaze
  // re-tuned (again the desk path alone); 9: the desk's printed boxes (books, carton, keyboard) carry their
  // print upright on their sides, where it was smeared or mirrored (desk scenes alone, on any path).
  const bool desk_scene = c.scene.rfind("desk-", 0) == 0;
  s << " generator=" << (desk_scene ? 9 : c.trajectory == "desk" ? 8 : 6);
  return s.str();
}

std::string synthetic_folder_name(const SequenceConfig& c) {
  std::string folder = describe(c);
  for (char& ch : folder)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-') ch = '_';
  // A file name has at most 255 bytes (and the generator adds ".tmp.PID"): a longer description keeps its
  // first 160 characters and a hash of the whole (FNV-1a, 64 bits), so two configs still get two folders
  // and every shorter name, hence every folder generated before, stays as it was.
  if (folder.size() > 200) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char ch : describe(c)) h = (h ^ ch) * 0x100000001b3ULL;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    folder = folder.substr(0, 160) + "_" + hex;
  }
  return folder;
}

}  // namespace rgbd::synth
