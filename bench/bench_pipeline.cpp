// The real-time pipeline (apps/realtime/pipeline.hpp) over the extended tour
// rendered into memory once (631 stereo frames 640x480 and the 51 frames of
// the gaze set-up; rendering and the recognizer's training are not timed),
// against its paper-literal form in the same run: one thread, the landmark
// cascade's full pass on every frame, no predicted regions (the same gaze
// and recognition rates). One iteration each (a whole sequence; the filter
// is not restartable mid-sequence). Counters: frames/s and per-stage ms per
// frame. HOROPTER_BENCH_FRAMES (environment) limits the frames (default all).
//
//   build/apps/realtime/bench_pipeline --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "horopter/recognition/landmark_sensor.hpp"
#include "pipeline.hpp"

namespace {

using namespace horopter;

struct Data {
  demo::DemoScene scene;
  realtime::Sequence seq;
  realtime::Recognition rec;
};

const Data& data() {
  static const Data d = [] {
    Data x;
    const std::string text = demo::embedded_scene_text();
    x.scene = demo::load_demo_scene(text, "embedded demo scene");
    const char* env = std::getenv("HOROPTER_BENCH_FRAMES");
    const long frames = env ? std::atol(env) : 0;
    x.seq = realtime::render_sequence(realtime::extended_tour(text, "embedded demo scene", 31.5), x.scene, frames, {});
    x.rec = realtime::train_recognition(x.scene);
    return x;
  }();
  return d;
}

void run(benchmark::State& state, const realtime::Options& o) {
  const Data& d = data();
  realtime::Result r;
  for (auto _ : state) {
    const slam::SlamOptions so = realtime::slam_options(o);
    auto sensor = std::make_shared<recognition::CascadeLandmarkSensor>(so.front_end.landmarks);
    r = realtime::run_pipeline(d.seq, d.rec, d.scene, o, sensor);
    state.SetIterationTime(r.wall_s);
  }
  using FT = realtime::FrameTimes;
  state.counters["frames"] = static_cast<double>(r.frames.size());
  state.counters["fps"] = r.fps();
  state.counters["frame_ms"] = r.mean(&FT::frame);
  state.counters["slam_ms"] = r.mean(&FT::slam);
  state.counters["ekf_ms"] = r.mean(&FT::ekf);
  state.counters["stereo_ms"] = r.mean(&FT::stereo);
  state.counters["landmarks_ms"] = r.mean(&FT::landmarks);
  state.counters["cascade_ms"] = r.mean(&FT::detect);
  state.counters["lm3d_ms"] = r.mean(&FT::landmark_3d);
  state.counters["lm_wait_ms"] = r.mean(&FT::landmark_wait);
  state.counters["gaze_ms"] = r.mean(&FT::gaze);
  state.counters["recog_ms"] = r.mean(&FT::recognition);
  state.counters["ate_m"] = r.errors.ate_rmse;
  state.counters["landmarks"] = r.landmarks_in_map;
}

void BM_pipeline_realtime(benchmark::State& state) {
  realtime::Options o;  // k = 10, predicted regions, two threads, recognition every 5th frame
  run(state, o);
}

void BM_baseline_serial_full_every_frame(benchmark::State& state) {
  realtime::Options o;
  o.discovery_every = 1;
  o.predicted = false;
  o.concurrent = false;
  run(state, o);
}

}  // namespace

BENCHMARK(BM_pipeline_realtime)->Name("pipeline/realtime")->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_baseline_serial_full_every_frame)
    ->Name("baseline/serial_full_pass_every_frame")
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
