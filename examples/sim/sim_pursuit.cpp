// sim_pursuit: the driven head of horopter::sim in a closed loop. Each frame
// the head gets pan/tilt velocity commands that turn the left wide camera
// toward the tracked object's image box centre (a proportional controller on
// the object's ground-truth box, standing in for a tracker), goes through the
// scene's actuator model (delay, limits, encoder noise), and the frame is
// rendered from the resulting joint state and written with commands.csv.
//   sim_pursuit --scene examples/sim/scenes/foveation_moving_object.json --out out/pursuit [--frames N]
// Prints the object's offset from the image centre per frame (pixels).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "horopter/detail/frame_count.hpp"
#include "horopter/detail/program_main.hpp"
#include "horopter/sim.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Pursue a moving object with the sim's driven head (Simulator::step)"};
  std::string scene, out, object = "ball", data_cache;
  int camera = 0;
  long frames = -1;
  double gain = 4.0;
  app.add_option("--scene", scene, "scene file with a moving object and actuators")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output folder, new or empty (created); empty: no files");
  app.add_option("--object", object, "name of the object to pursue");
  app.add_option("--camera", camera, "index of the camera that should centre it");
  app.add_option("--gain", gain, "proportional gain (1/s) from the angular offset to the joint velocity");
  app.add_option("--frames", frames, "frames to run (-1: the scene's)");
  app.add_option("--data-cache", data_cache, "folder for ${HOROPTER_DATA_CACHE} in the scene file");
  return horopter::detail::guarded_main<CLI::ParseError>("sim_pursuit", app, [&]() -> int {
    app.parse(argc, argv);
    horopter::detail::check_frame_count(frames, "sim_pursuit: --frames", "the scene's");
    if (!std::isfinite(gain))
      throw horopter::InvalidArgument("sim_pursuit: --gain must be finite", {}, std::to_string(gain));
    if (!out.empty()) {  // an earlier run's frames must not stay beside the new ground truth
      std::error_code ec;
      if (std::filesystem::exists(out, ec) && !(std::filesystem::is_directory(out, ec) && std::filesystem::is_empty(out, ec)))
        throw horopter::IoError("sim_pursuit: --out must be a new or empty folder", out);
    }
    horopter::sim::SceneFileOptions opt;
    opt.data_cache = data_cache;
    horopter::sim::Simulator sim(horopter::sim::load_scene_file(scene, opt));
    if (camera < 0 || camera >= static_cast<int>(sim.spec().cameras.size()))
      throw horopter::InvalidArgument("sim_pursuit: --camera is not a camera of the scene (" +
                                          std::to_string(sim.spec().cameras.size()) + " cameras)",
                                      scene, std::to_string(camera));
    int target = -1;
    for (std::size_t k = 0; k < sim.spec().scene.objects().size(); ++k)
      if (sim.spec().scene.objects()[k].name == object) target = static_cast<int>(k);
    if (target < 0) throw horopter::InvalidArgument("sim_pursuit: the scene has no object of that name", scene, object);
    const auto& cam = sim.spec().cameras[static_cast<std::size_t>(camera)].camera;
    std::optional<horopter::sim::SequenceWriter> writer;
    if (!out.empty()) writer.emplace(out, sim.spec());
    horopter::sim::JointCommand cmd = horopter::sim::JointCommand::velocity({});
    const long run = frames < 0 ? sim.spec().frames : std::min<long>(frames, sim.spec().frames);
    for (long n = 0; n < run; ++n) {
      const horopter::sim::Frame f = sim.step(cmd);
      if (writer) writer->write(f);
      const auto& ov = f.object_views[static_cast<std::size_t>(camera * static_cast<int>(f.objects.size()) + target)];
      double du = 0, dv = 0;
      if (ov.visible_pixels > 0) {
        du = 0.5 * (ov.x_min + ov.x_max) - cam.cx();
        dv = 0.5 * (ov.y_min + ov.y_max) - cam.cy();
        // pan > 0 turns right (image +u), tilt > 0 looks up (image -v).
        cmd.value[0] = gain * std::atan2(du, cam.fx());
        cmd.value[1] = -gain * std::atan2(dv, cam.fy());
      } else {
        cmd.value[0] = cmd.value[1] = 0;
      }
      std::printf("%ld %.3f offset %+.1f %+.1f px  pan %+.4f (encoder %+.4f) tilt %+.4f rad\n", n, f.truth.t, du, dv,
                  f.drive->joints.pan, f.drive->encoders.pan, f.drive->joints.tilt);
    }
    if (writer) writer->finish();
    return 0;
  });
}
