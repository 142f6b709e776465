// The scene file (JSON): loads or raises InputError. The input is written as scenes/scene.json in
// a scratch folder that also holds arms/octarm.json, so the stored scenes' "../arms/octarm.json"
// (the seeds) resolve and the fuzzer gets past the arm to the objects; "../cache/..." meshes do not.
#include <filesystem>

#include "cdecom/io/scene.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const std::string d = cdecom::fuzz::scratch_path("scene");
    std::filesystem::create_directories(d + "/scenes");
    std::filesystem::create_directories(d + "/arms");
    std::ofstream(d + "/arms/octarm.json") << R"({"sections": [{"radius": 0.045}, {"radius": 0.035}, {"radius": 0.025}]})";
    return d;
  }();
  const std::string path = dir + "/scenes/scene.json";
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  try {
    const cdecom::Scene scene = cdecom::load_scene(path);
    if (scene.object.triangles.empty()) cdecom::fuzz::broken("a scene without triangles");
    for (const auto& v : scene.object.vertices)
      if (!v.allFinite()) cdecom::fuzz::broken("non-finite scene vertex");
  } catch (const cdecom::InputError&) {
  }
  return 0;
}
