#pragma once
// The scenes the ray-traced generator renders, each a triangle mesh with materials:
//   room-WxL[xH]     the box room of scene.hpp (walls, furniture boxes, posters) as triangles;
//   clutter-WxL[xH]  the same walls and posters with procedural indoor clutter: tables and chairs on legs,
//                    shelves with objects, a sofa, bins, balls, a lamp, a leaning board, all at random
//                    orientations, textures from nearly plain to busy, dark and shiny materials;
//   desk-WxL[xH]     the clutter room with an office desk in front of its centre (monitor, keyboard, books,
//                    mugs, papers): the scene of fr1/xyz, for the `desk` camera path;
//   mesh:FILE        a user's own mesh (PLY, OBJ, ... through Assimp), vertex colours or a texture.
#include <string>
#include <vector>

#include "harness/synth/mesh.hpp"
#include "harness/synth/scene.hpp"

namespace rgbd::synth {

struct MeshScene {
  TriangleMesh mesh;
  SceneConfig room;                 ///< the room the camera paths move in (a loaded mesh: its bounding box)
  std::vector<Landmark> landmarks;  ///< posters (none in a loaded mesh)
};

/// "room-...", "clutter-...", "desk-..." or "mesh:FILE".
bool is_mesh_scene_name(const std::string& name);

/// The scene of that name (`config` carries seed and furniture counts; room sizes come from the name); a
/// mesh:FILE is loaded (OBJ, glTF, FBX and Collada are y up and turned to z up; PLY and STL are taken as
/// z up) and shifted so that its bounding box starts at the origin; the camera paths then move about the
/// box's centre. ConfigError on a bad name, InputError on an unreadable or empty file.
MeshScene build_mesh_scene(const std::string& scene_name, const SceneConfig& config);

/// The box room as triangles: one quad per face with that face's texture, offset and shade.
MeshScene box_room_mesh(const Scene& scene);

/// Loads a triangle mesh file with Assimp (harness/synth/mesh_file.cpp).
TriangleMesh load_mesh_file(const std::string& path);

}  // namespace rgbd::synth
