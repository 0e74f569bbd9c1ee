// The baseline of the FBX benchmark (bench/run-fbx-benchmark, issue 18): Assimp alone importing
// the file, with the importer settings and post-processing steps the FBX reader uses
// (io/assimp_import.hpp), and nothing else; with emotionize's allocator settings
// (cli/allocator_tuning.hpp), which alone make Assimp's import about twice as fast, so the ratio
// measures emotionize's own work rather than malloc's configuration.
//
// Usage: assimp_import_baseline FILE.fbx   (prints the vertex and animation count; exit 1 on
// failure)

#include <cstdio>

#include <assimp/scene.h>

#include "cli/allocator_tuning.hpp"
#include "io/assimp_import.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.fbx\n", argv[0]);
    return 2;
  }
  emotionize::tuneAllocatorForClips();
  Assimp::Importer importer;
  emotionize::configureAssimpImporter(importer);
  const aiScene* scene = importer.ReadFile(argv[1], emotionize::kAssimpImportFlags);
  if (scene == nullptr) {
    std::fprintf(stderr, "%s: %s\n", argv[1], importer.GetErrorString());
    return 1;
  }
  unsigned vertices = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    vertices += scene->mMeshes[m]->mNumVertices;
  }
  std::printf("%u vertices, %u animations\n", vertices, scene->mNumAnimations);
  return 0;
}
