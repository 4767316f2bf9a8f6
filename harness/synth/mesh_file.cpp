// Loading a user's mesh for `--scene mesh:FILE` with Assimp (Debian libassimp-dev): PLY, OBJ (+ MTL and
// its diffuse texture), glTF, STL and the other formats it reads. Its own translation unit: Assimp's
// headers are heavy and only this file needs them.
#include <cctype>
#include <filesystem>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <opencv2/imgcodecs.hpp>

#include "harness/core/error.hpp"
#include "harness/synth/mesh_scene.hpp"

namespace rgbd::synth {

TriangleMesh load_mesh_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such mesh file");
  Assimp::Importer importer;
  const aiScene* sc = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                  aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!sc || !sc->mRootNode) throw InputError(path + ": cannot read it as a mesh (" + importer.GetErrorString() + ")");
  TriangleMesh out;
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  const bool y_up = ext == ".obj" || ext == ".gltf" || ext == ".glb" || ext == ".fbx" || ext == ".dae";
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<int> material_of(sc->mNumMaterials, -1);
  for (unsigned i = 0; i < sc->mNumMaterials; ++i) {
    Material m;
    aiColor3D diffuse(0.67f, 0.67f, 0.67f);
    sc->mMaterials[i]->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse);
    m.colour = cv::Vec3f(255.f * diffuse.b, 255.f * diffuse.g, 255.f * diffuse.r);
    aiString tex;
    if (sc->mMaterials[i]->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS) {
      const std::string file = (folder / tex.C_Str()).string();
      m.texture = cv::imread(file, cv::IMREAD_COLOR);
      if (m.texture.empty()) throw InputError(path + ": its texture " + file + " cannot be read");
      m.uv_mapped = true;
    }
    material_of[i] = out.add_material(std::move(m));
  }
  if (out.materials.empty()) out.add_material(Material{});
  bool any_colours = false, any_uvs = false;
  for (unsigned k = 0; k < sc->mNumMeshes; ++k)
    any_colours |= sc->mMeshes[k]->HasVertexColors(0), any_uvs |= sc->mMeshes[k]->HasTextureCoords(0);
  for (unsigned k = 0; k < sc->mNumMeshes; ++k) {
    const aiMesh* mesh = sc->mMeshes[k];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines
    const int base = int(out.vertices.size());
    const int mat = material_of.empty() ? 0 : material_of[mesh->mMaterialIndex];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      // Formats whose convention is y up (OBJ, glTF, FBX, Collada) to the generator's z-up world:
      // (x, y, z) -> (x, -z, y). PLY and STL (scans, CAD) are taken as z up, as they are written.
      const aiVector3D& p = mesh->mVertices[v];
      if (y_up)
        out.vertices.emplace_back(p.x, -p.z, p.y);
      else
        out.vertices.emplace_back(p.x, p.y, p.z);
      if (any_colours) {
        const aiColor4D c = mesh->HasVertexColors(0) ? mesh->mColors[0][v] : aiColor4D(0.67f, 0.67f, 0.67f, 1.f);
        out.vertex_colours.emplace_back(255.f * c.b, 255.f * c.g, 255.f * c.r);
      }
      if (any_uvs) {
        const aiVector3D uv = mesh->HasTextureCoords(0) ? mesh->mTextureCoords[0][v] : aiVector3D(0, 0, 0);
        out.uvs.emplace_back(uv.x, uv.y);
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                                 base + int(face.mIndices[2]));
      out.material.push_back(mat);
    }
  }
  if (out.triangles.empty()) throw InputError(path + ": the file holds no triangles");
  return out;
}

}  // namespace rgbd::synth
