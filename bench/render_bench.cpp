// Renderer throughput at 1280 x 720 with 100 robots: drawing, PNG encoding, frames/s
// through FrameWriter, and frames/s into an mp4. Targets on 2 cores: >= 120 frames/s to
// PNG, >= 70 frames/s to mp4.
//
//   formsim_render_bench                      # 5 repetitions, medians, CSV in render_bench.csv
//   formsim_render_bench --benchmark_filter=Png --benchmark_out=x.csv --benchmark_out_format=csv

#include <formsim/render/frame_writer.hpp>
#include <formsim/render/image.hpp>
#include <formsim/render/offscreen_context.hpp>
#include <formsim/render/scene_drawer.hpp>
#include <formsim/render/synthetic_scene.hpp>
#include <formsim/render/video_writer.hpp>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace formsim;
using namespace formsim::render;

constexpr int kWidth = 1280, kHeight = 720;
constexpr int kFramesPerRun = 90;

/// One GL context, drawer and a cycle of distinct 100-robot snapshots, made once.
struct Stage {
  OffscreenContext context;
  SceneDrawer drawer;
  std::vector<engine::WorldSnapshot> snapshots;
  std::string error;
  bool ok = false;

  Stage() {
    ::unsetenv("DISPLAY");
    ok = context.create(kWidth, kHeight, error) &&
         drawer.init(&OffscreenContext::procAddress, error);
    SyntheticSceneOptions options;
    options.robots = 100;
    for (int k = 0; k < 30; ++k) {
      options.t = 10.0 + k / 30.0;
      snapshots.push_back(syntheticSnapshot(options));
    }
  }
  std::span<const std::uint8_t> drawFrame(std::size_t k) {
    drawer.draw(snapshots[k % snapshots.size()], kWidth, kHeight);
    return context.finishFrame();
  }
};

Stage& stage() {
  static Stage s;
  return s;
}

/// CPU time of the whole process (every thread: llvmpipe's, the encoders', ffmpeg's is
/// not included), ms. On a shared machine this is steadier than wall time.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

/// Reports frames/s and the process CPU per frame, from which the frame rate on two
/// otherwise idle cores is bounded by 2000 / cpu_ms_per_frame.
void report(benchmark::State& state, std::int64_t frames, double cpuMs) {
  state.SetItemsProcessed(frames);
  state.counters["cpu_ms_per_frame"] = frames > 0 ? cpuMs / static_cast<double>(frames) : 0.0;
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("formsim_render_bench_" + name);
}

void drawFrame(benchmark::State& state) {
  Stage& s = stage();
  if (!s.ok) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  std::size_t k = 0;
  const double cpu0 = processCpuMs();
  for (auto _ : state) {
    auto pixels = s.drawFrame(k++);
    benchmark::DoNotOptimize(pixels.data());
  }
  report(state, state.iterations(), processCpuMs() - cpu0);
}
BENCHMARK(drawFrame)
    ->Name("DrawFrame/1280x720/100robots")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void encodePngFrame(benchmark::State& state) {
  Stage& s = stage();
  if (!s.ok) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  const auto pixels = s.drawFrame(0);
  const std::vector<std::uint8_t> frame(pixels.begin(), pixels.end());
  std::vector<std::uint8_t> bytes;
  std::string error;
  const double cpu0 = processCpuMs();
  for (auto _ : state) {
    encodePng(frame, kWidth, kHeight, {}, bytes, error);
    benchmark::DoNotOptimize(bytes.data());
  }
  report(state, state.iterations(), processCpuMs() - cpu0);
  state.SetLabel(std::to_string(bytes.size() / 1024) + " kB per frame");
}
BENCHMARK(encodePngFrame)
    ->Name("EncodePng/1280x720/level1")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void framesToPng(benchmark::State& state) {
  Stage& s = stage();
  if (!s.ok) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  const auto dir = scratch("frames");
  std::string error;
  const double cpu0 = processCpuMs();
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    FrameWriter writer;
    FrameWriterSettings settings;
    settings.dir = dir;
    if (!writer.open(settings, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    // As the Recorder does: OSMesa renders straight into a writer buffer.
    for (int k = 0; k < kFramesPerRun; ++k) {
      std::shared_ptr<Image> image = writer.takeBuffer(kWidth, kHeight);
      s.context.setTarget(image->rgba.data());
      s.drawFrame(static_cast<std::size_t>(k));
      writer.push(image, 1, error);
    }
    s.context.setTarget(nullptr);
    if (!writer.finish(error)) {
      state.SkipWithError(error.c_str());
      return;
    }
  }
  report(state, state.iterations() * kFramesPerRun, processCpuMs() - cpu0);
  std::filesystem::remove_all(dir);
}
BENCHMARK(framesToPng)
    ->Name("EndToEnd/FrameWriter/fps")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void framesToMp4(benchmark::State& state) {
  Stage& s = stage();
  if (!s.ok) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  if (findExecutable("ffmpeg").empty()) {
    state.SkipWithError("ffmpeg is not on PATH");
    return;
  }
  const auto file = scratch("video.mp4");
  std::string error;
  const double cpu0 = processCpuMs();
  for (auto _ : state) {
    VideoWriter video;
    VideoSettings settings;
    settings.file = file;
    settings.overwrite = true;
    settings.width = kWidth;
    settings.height = kHeight;
    if (!video.open(settings, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    for (int k = 0; k < kFramesPerRun; ++k) {
      video.push(s.drawFrame(static_cast<std::size_t>(k)), 1, error);
    }
    if (!video.finish(error)) {
      state.SkipWithError(error.c_str());
      return;
    }
  }
  // ffmpeg's own CPU is not in this process's count.
  report(state, state.iterations() * kFramesPerRun, processCpuMs() - cpu0);
  std::filesystem::remove(file);
}
BENCHMARK(framesToMp4)
    ->Name("EndToEnd/VideoWriter/fps")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // Defaults: medians over 5 repetitions, and a CSV next to the console table.
  std::vector<std::string> args(argv, argv + argc);
  const auto has = [&](const char* flag) {
    for (const auto& a : args) {
      if (a.rfind(flag, 0) == 0) {
        return true;
      }
    }
    return false;
  };
  if (!has("--benchmark_repetitions")) {
    args.emplace_back("--benchmark_repetitions=5");
  }
  if (!has("--benchmark_report_aggregates_only")) {
    args.emplace_back("--benchmark_report_aggregates_only=true");
  }
  if (!has("--benchmark_out=")) {
    args.emplace_back("--benchmark_out=render_bench.csv");
  }
  if (!has("--benchmark_out_format")) {
    args.emplace_back("--benchmark_out_format=csv");
  }
  std::vector<char*> pointers;
  for (auto& a : args) {
    pointers.push_back(a.data());
  }
  int count = static_cast<int>(pointers.size());
  benchmark::Initialize(&count, pointers.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
