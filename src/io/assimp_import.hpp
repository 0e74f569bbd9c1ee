#pragma once
// How the FBX/Collada reader asks Assimp to import, in one place so that the benchmark's
// baseline (bench/assimp_import_baseline.cpp) imports exactly as the reader does.
//
// Post-processing: triangles only, identical vertices joined (FBX stores one vertex per
// polygon corner), at most four bone weights per vertex, normals generated where the file has
// none, texture coordinates flipped to glTF's top-left origin, and Assimp's own consistency
// check of the result. FBX pivots are not preserved as extra nodes where Assimp can fold them,
// cameras and lights are not read, and Collada nodes keep their names (not their ids). FBX in
// strict mode: an object Assimp cannot read (a damaged compressed key array) fails the import
// instead of being dropped with a log line, which would convert the file without that curve.

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>

namespace emotionize {

inline constexpr unsigned kAssimpImportFlags =
    aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_LimitBoneWeights |
    aiProcess_GenSmoothNormals | aiProcess_FlipUVs | aiProcess_ValidateDataStructure;

inline void configureAssimpImporter(Assimp::Importer& importer) {
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_STRICT_MODE, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_CAMERAS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_LIGHTS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);
}

} // namespace emotionize
