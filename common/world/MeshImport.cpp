#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <system_error>

#include "world/Importers.hpp"

namespace ariadne::world {

MeshImportResult ImportMesh(const std::filesystem::path& file) {
    MeshImportResult result;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        result.error = "mesh file '" + file.string() + "' does not exist";
        return result;
    }
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    // Points and lines are skipped below (not removed by assimp, which would then refuse a file
    // without triangles as unreadable).
    const unsigned flags =
        aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices;
    const aiScene* scene = importer.ReadFile(file.string(), flags);
    if (scene == nullptr) {
        result.error =
            "cannot read mesh file '" + file.string() + "': " + importer.GetErrorString();
        return result;
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* mesh = scene->mMeshes[m];
        const auto base = static_cast<std::uint32_t>(result.vertices.size());
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            result.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            result.triangles.push_back(
                {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    if (result.triangles.empty()) {
        result.error = "mesh file '" + file.string() + "' holds no triangles";
        result.vertices.clear();
    }
    return result;
}

}  // namespace ariadne::world
