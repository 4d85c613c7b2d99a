// SPDX-License-Identifier: MIT
#include "bench/bench.h"

#include "bench/fixed_function.h"
#include "bench/lobe_studies.h"
#include "choice/exact_sphere.h"
#include "choice/measure.h"
#include "core/atomic_file.h"
#include "gl/render_target.h"
#include "image/png.h"
#include "render/renderer.h"
#include "scene/shapes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

namespace illum {
namespace {

using choice::Accuracy;
using choice::alternate;
using choice::benchScene;
using choice::compare;
using choice::kRadius;
using choice::percentile;
using choice::Timing;
using Clock = std::chrono::steady_clock;

// The programs measured; "flat" is the unlit cost floor.
struct Program {
  std::string name;
  std::optional<ShadingModel> model;  // none: flat
};

const std::vector<Program>& programs() {
  static const std::vector<Program> all = [] {
    std::vector<Program> list = {{"flat", std::nullopt}};
    for (const ProgramInfo& program : kPrograms)
      list.push_back({std::string(program.name), program.model});
    return list;
  }();
  return all;
}

std::string cpuName() {
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string quoted(const std::string& text) {
  return "\"" + text + "\"";
}

// Everything a cell needs, uploaded once per tessellation and light count.
// A whole `illum render` process for one 1080p frame, with Mesa's shader cache warm.
Status processTarget(const BenchJob& job, std::ostringstream& csv) {
  if (job.executable.empty()) return success();
  const auto folder = job.out / "process-frame";
  const std::string command = "'" + job.executable.string() +
                              "' render --model phong --size 1920x1080 --out '" + folder.string() +
                              "' >/dev/null 2>&1";
  std::vector<double> seconds;
  for (int i = 0; i < 4; ++i) {
    const auto start = Clock::now();
    if (std::system(command.c_str()) != 0)
      return Error{ErrorKind::GlFailure, "bench", "the child illum render failed"};
    if (i > 0) seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::error_code ec;
  std::filesystem::remove_all(folder, ec);
  csv << "one illum render process 1080p s," << percentile(seconds, 0.5) << ",<= 0.35\n";
  return success();
}

class Bench {
 public:
  explicit Bench(const std::function<void(const std::string&)>& log) : log_(log) {}

  Status run(const BenchJob& job);

 private:
  struct Cell {
    std::string program;
    std::size_t triangles;
    int segments, lights, width, height;
    Timing timing;
    Accuracy accuracy;
  };

  Status measure(int segments, int lights, int width, int height, int pairs, bool withError);
  const choice::ExactFrame& exact(const Scene& scene, int width, int height, lighting::Lobe lobe,
                                  bool specularOnly);
  Status targets(const BenchJob& job, std::ostringstream& csv);
  Status noteTimerQuery();
  // Highlight kept against tessellation, per shininess (error only, at 640x360, one light).
  Status highlightCsv(std::ostringstream& csv);

  const std::function<void(const std::string&)>& log_;
  std::vector<Cell> cells_;
  std::map<std::tuple<int, int, int, lighting::Lobe, bool, double>, choice::ExactFrame> exact_;
  std::size_t cellsTotal_ = 0;
};

const choice::ExactFrame& Bench::exact(const Scene& scene, int width, int height,
                                       lighting::Lobe lobe, bool specularOnly) {
  const auto key = std::tuple{int(scene.lights.size()),
                              width,
                              height,
                              lobe,
                              specularOnly,
                              scene.materials[0].constants.shininess};
  auto found = exact_.find(key);
  if (found == exact_.end()) {
    lighting::MaterialConstants material = scene.materials[0].constants;
    if (specularOnly) material.kAmbient = material.kDiffuse = 0.0;
    found = exact_
                .emplace(key, choice::exactSphere(kRadius, material, scene, *scene.camera, width,
                                                  height, lobe))
                .first;
  }
  return found->second;
}

Status Bench::measure(int segments, int lights, int width, int height, int pairs, bool withError) {
  const Scene scene = benchScene(segments, lights, 32.0);
  Scene specular = scene;
  specular.materials[0].constants.kAmbient = specular.materials[0].constants.kDiffuse = 0.0;
  Renderer renderer;
  renderer.upload(scene);
  for (ShadingModel model : kAllShadingModels)
    if (Status status = renderer.prepare(scene, model); !status) return status;
  auto target = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba8);
  if (!target) return target.error();
  auto floatTarget = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba32F);
  if (!floatTarget) return floatTarget.error();
  const Camera& camera = *scene.camera;
  const Viewport viewport{0, 0, width, height};
  const auto flat = [&] {
    target->bind();
    (void)renderer.drawUnlit(scene, camera, viewport);
  };
  for (const Program& program : programs()) {
    Cell cell{
        program.name, scene.meshes[0].triangleCount(), segments, lights, width, height, {}, {}};
    Status status = success();
    const auto frame = [&] {
      target->bind();
      status = program.model ? renderer.draw(scene, camera, *program.model, viewport)
                             : renderer.drawUnlit(scene, camera, viewport);
    };
    cell.timing = alternate(frame, flat, pairs);
    if (!status) return status;
    if (withError) {
      const lighting::Lobe lobe =
          program.model ? programInfo(*program.model).lobe : lighting::Lobe::Phong;
      floatTarget->bind();
      if (program.model) {
        if (Status s = renderer.draw(scene, camera, *program.model, viewport); !s) return s;
      } else if (Status s = renderer.drawUnlit(scene, camera, viewport); !s) {
        return s;
      }
      const std::vector<float> pixels = floatTarget->readRgba32F();
      std::vector<float> specularPixels;
      if (program.model) {
        floatTarget->bind();
        if (Status s = renderer.draw(specular, camera, *program.model, viewport); !s) return s;
        specularPixels = floatTarget->readRgba32F();
      }
      cell.accuracy = compare(pixels, exact(scene, width, height, lobe, false), specularPixels,
                              exact(scene, width, height, lobe, true));
    }
    cells_.push_back(cell);
    char line[200];
    std::snprintf(line, sizeof line,
                  "bench: [%zu/%zu] %-13s %7zu triangles %2d lights %4dx%-4d %8.2f ms  x%.2f flat"
                  "  rmse %.2f  highlight %.2f",
                  cells_.size(), cellsTotal_, program.name.c_str(), cell.triangles, lights, width,
                  height, cell.timing.medianA, cell.timing.ratio, cell.accuracy.rmse,
                  cell.accuracy.highlightKept);
    log_(line);
  }
  return success();
}

Status Bench::targets(const BenchJob& job, std::ostringstream& csv) {
  // The probe's setting: 1080p, a 9.8k-triangle sphere over a third of the frame.
  const int width = 1920, height = 1080, segments = 70;
  csv << "figure,value,target\n";
  const int pairs = job.quick ? 8 : 20;
  auto target = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba8);
  if (!target) return target.error();
  const Viewport viewport{0, 0, width, height};
  std::map<int, std::unique_ptr<Renderer>> renderers;
  std::map<int, Scene> scenes;
  for (int lights : {1, 4, 8}) {
    scenes[lights] = benchScene(segments, lights, 32.0);
    renderers[lights] = std::make_unique<Renderer>();
    renderers[lights]->upload(scenes[lights]);
  }
  const auto drawer = [&](int lights, std::optional<ShadingModel> model) {
    return std::function<void()>([&, lights, model] {
      target->bind();
      if (model)
        (void)renderers[lights]->draw(scenes[lights], *scenes[lights].camera, *model, viewport);
      else
        (void)renderers[lights]->drawUnlit(scenes[lights], *scenes[lights].camera, viewport);
    });
  };
  for (auto [lights, goal] : {std::pair{1, 2.35}, {4, 4.1}, {8, 6.1}}) {
    const Timing t =
        alternate(drawer(lights, ShadingModel::Phong), drawer(lights, std::nullopt), pairs);
    csv << "phong/flat " << lights << " lights," << t.ratio << ",<= " << goal << "\n";
  }
  const Timing blinn =
      alternate(drawer(4, ShadingModel::Blinn), drawer(4, ShadingModel::Phong), pairs);
  csv << "blinn/phong 4 lights," << blinn.ratio << ",<= 1.0\n";
  const Timing lightCost =
      alternate(drawer(1, ShadingModel::Phong), drawer(8, ShadingModel::Phong), pairs);
  csv << "phong 1 light/8 lights," << lightCost.ratio << ",<= 0.4\n";
  // What compiling the light count saves: the same 1- and 4-light frames from a loop
  // bounded by a uniform over arrays of 16 (the design illum rejected).
  for (int lights : {1, 4}) {
    Renderer uniformLoop;
    uniformLoop.useUniformLightLoop(true);
    uniformLoop.upload(scenes[lights]);
    const Timing loop = alternate(
        drawer(lights, ShadingModel::Phong),
        [&, lights] {
          target->bind();
          (void)uniformLoop.draw(scenes[lights], *scenes[lights].camera, ShadingModel::Phong,
                                 viewport);
        },
        pairs);
    csv << "phong " << lights << " light(s) compiled count/uniform loop," << loop.ratio << ",< 1\n";
  }

  // The peer: gouraud-blinn with normalization off against Mesa's fixed-function lighting,
  // which computes the same per vertex (tests/peer checks the pixels agree within 1/255).
  if (job.context) {
    auto peer = bench::FixedFunctionPeer::load(*job.context);
    if (peer) {
      Scene unnormalized = scenes[4];
      unnormalized.materials[0].constants.normalized = false;
      const Timing t = alternate(
          [&] {
            target->bind();
            (void)renderers[4]->draw(unnormalized, *unnormalized.camera, ShadingModel::GouraudBlinn,
                                     viewport);
          },
          [&] {
            target->bind();
            peer->draw(unnormalized, *unnormalized.camera, viewport);
          },
          pairs);
      csv << "gouraud-blinn/fixed-function 4 lights," << t.ratio << ",<= 1.0\n";
    } else {
      log_("bench: no fixed-function peer: " + peer.error().line());
    }
  }

  // PNG encoding and capture: a real 4-light Phong frame.
  drawer(4, ShadingModel::Phong)();
  const Image frame{width, height, target->readRgba8()};
  std::vector<double> encode, capture;
  for (int i = 0; i < 5; ++i) {
    auto start = Clock::now();
    const auto png = encodePng(frame, false);
    encode.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    start = Clock::now();
    drawer(4, ShadingModel::Phong)();
    const Image captured{width, height, target->readRgba8()};
    (void)encodePng(captured, false);
    capture.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  csv << "png encode 1080p ms," << percentile(encode, 0.5) << ",<= 40\n";
  csv << "capture 1080p 4-light phong fps," << 1000.0 / percentile(capture, 0.5) << ",>= 13\n";

  return processTarget(job, csv);
}

// Mesa 22.3's llvmpipe answers about 0 for GL_TIME_ELAPSED: said, rather than used.
Status Bench::noteTimerQuery() {
  const Scene scene = benchScene(100, 4, 32.0);
  Renderer r;
  r.upload(scene);
  auto target = gl::RenderTarget::create(640, 360, gl::ColorFormat::Rgba8);
  if (!target) return target.error();
  auto query = gl::Query::create();
  const auto start = Clock::now();
  glBeginQuery(GL_TIME_ELAPSED, query.id());
  target->bind();
  (void)r.draw(scene, *scene.camera, ShadingModel::Phong, {0, 0, 640, 360});
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  const double wall = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  GLuint64 nanoseconds = 0;
  glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &nanoseconds);
  char line[200];
  std::snprintf(line, sizeof line, "bench: GL_TIME_ELAPSED read %.3f ms for a %.2f ms frame: %s",
                double(nanoseconds) * 1e-6, wall,
                double(nanoseconds) * 1e-6 > 0.1 * wall
                    ? "usable, but wall time is what is reported"
                    : "unusable here; wall time around glFinish is used");
  log_(line);
  return success();
}

Status Bench::highlightCsv(std::ostringstream& highlight) {
  // Highlight kept against tessellation, per shininess (error only, at 640x360, one light).
  // One highlight position flatters Gouraud, so the sphere is also turned by fractions of a
  // cell (8 steps in longitude, 4 in latitude) to sweep the highlight across it: the mean and
  // the worst of those, and the worst loss in levels, the exact peak times what was lost.
  highlight << "program,segments,triangles,shininess,highlight_kept,rmse,kept_mean,kept_worst,"
               "lost_levels_worst\n";
  for (double n : {8.0, 32.0, 128.0, 512.0}) {
    for (int segment : {16, 32, 64, 128, 256}) {
      Scene scene = benchScene(segment, 1, n);
      Scene specular = scene;
      specular.materials[0].constants.kAmbient = specular.materials[0].constants.kDiffuse = 0.0;
      Renderer r;
      r.upload(scene);
      auto target = gl::RenderTarget::create(640, 360, gl::ColorFormat::Rgba32F);
      if (!target) return target.error();
      const choice::ExactFrame& exactSpecular = exact(scene, 640, 360, lighting::Lobe::Phong, true);
      for (ShadingModel model : {ShadingModel::Gouraud, ShadingModel::Phong}) {
        target->bind();
        if (Status s = r.draw(scene, *scene.camera, model, {0, 0, 640, 360}); !s) return s;
        const auto pixels = target->readRgba32F();
        target->bind();
        if (Status s = r.draw(specular, *scene.camera, model, {0, 0, 640, 360}); !s) return s;
        const auto specularPixels = target->readRgba32F();
        const Accuracy a = compare(pixels, exact(scene, 640, 360, lighting::Lobe::Phong, false),
                                   specularPixels, exactSpecular);
        double keptSum = 0.0, keptWorst = 1e9;
        int offsets = 0;
        const double cell = 2.0 * lighting::kPi / segment;  // both a ring's and a segment's angle
        for (int along = 0; along < 8; ++along) {
          for (int across = 0; across < 4; ++across) {
            Scene turned = specular;
            turned.draws[0].worldFromLocal =
                glm::rotate(glm::rotate(glm::dmat4(1.0), cell * along / 8.0, {0.0, 1.0, 0.0}),
                            cell * across / 4.0, {1.0, 0.0, 0.0});
            target->bind();
            if (Status s = r.draw(turned, *scene.camera, model, {0, 0, 640, 360}); !s) return s;
            const auto turnedPixels = target->readRgba32F();
            const double kept =
                compare(turnedPixels, exactSpecular, turnedPixels, exactSpecular).highlightKept;
            keptSum += kept;
            keptWorst = std::min(keptWorst, kept);
            ++offsets;
          }
        }
        double peak = 0.0;
        for (std::size_t i = 0; i < exactSpecular.color.size(); ++i)
          if (exactSpecular.interior[i]) peak = std::max(peak, exactSpecular.color[i].g);
        highlight << nameOf(model) << ',' << segment << ',' << scene.meshes[0].triangleCount()
                  << ',' << n << ',' << a.highlightKept << ',' << a.rmse << ',' << keptSum / offsets
                  << ',' << keptWorst << ',' << 255.0 * peak * std::max(0.0, 1.0 - keptWorst)
                  << '\n';
      }
    }
  }
  return success();
}

Status Bench::run(const BenchJob& job) {
  std::error_code ec;
  std::filesystem::create_directories(job.out, ec);
  if (ec || !std::filesystem::is_directory(job.out))
    return Error{ErrorKind::OutputFailed, job.out.string(), "cannot create the output folder"};
  const std::string renderer = gl::text(GL_RENDERER), version = gl::text(GL_VERSION);
  const std::string mesa =
      version.find("Mesa") != std::string::npos ? version.substr(version.find("Mesa")) : version;
  const char* threadsEnv = std::getenv("LP_NUM_THREADS");
  const std::string threads =
      threadsEnv ? threadsEnv : std::to_string(std::thread::hardware_concurrency());

  // Triangles: about 100, 1k, 10k, 100k and (full run only) 1M.
  const std::vector<int> segments =
      job.quick ? std::vector<int>{10, 32, 100, 316} : std::vector<int>{10, 32, 100, 316, 1000};
  const std::vector<int> lights = {1, 4, 8, 16};
  const std::vector<std::pair<int, int>> sizes =
      job.quick ? std::vector<std::pair<int, int>>{{640, 360}}
                : std::vector<std::pair<int, int>>{{640, 360}, {1280, 720}, {1920, 1080}};
  const int pairs = job.quick ? 4 : 15;
  cellsTotal_ = segments.size() * lights.size() * sizes.size() * programs().size();
  log_("bench: " + renderer + ", " + version + (job.quick ? "; quick matrix" : "; full matrix"));

  if (Status status = noteTimerQuery(); !status) return status;

  for (auto [width, height] : sizes)
    for (int segment : segments)
      for (int count : lights)
        if (Status status = measure(segment, count, width, height, pairs, true); !status)
          return status;

  std::ostringstream csv;
  csv << "program,triangles,segments,lights,width,height,shininess,ms_median,ms_p10,ms_p90,"
         "first_frame_ms,ratio_to_flat,rmse,max_error,p99_error,bad_pixel_share,highlight_kept,"
         "renderer,mesa_version,cpu,threads\n";
  for (const Cell& cell : cells_) {
    csv << cell.program << ',' << cell.triangles << ',' << cell.segments << ',' << cell.lights
        << ',' << cell.width << ',' << cell.height << ",32," << cell.timing.medianA << ','
        << cell.timing.p10A << ',' << cell.timing.p90A << ',' << cell.timing.firstA << ','
        << cell.timing.ratio << ',' << cell.accuracy.rmse << ',' << cell.accuracy.maxError << ','
        << cell.accuracy.p99 << ',' << cell.accuracy.badShare << ',' << cell.accuracy.highlightKept
        << ',' << quoted(renderer) << ',' << quoted(mesa) << ',' << quoted(cpuName()) << ','
        << threads << '\n';
  }
  if (Status status = writeFileAtomically(job.out / "bench.csv", csv.str()); !status) return status;

  log_("bench: highlight kept against tessellation, swept across a cell");
  std::ostringstream highlight;
  if (Status status = highlightCsv(highlight); !status) return status;
  if (Status status = writeFileAtomically(job.out / "highlight.csv", highlight.str()); !status)
    return status;

  log_("bench: the Blinn exponent rule and the model's albedo (numerical integration)");
  if (Status status = writeFileAtomically(job.out / "blinn_rule.csv", bench::blinnRuleCsv());
      !status)
    return status;
  if (Status status = writeFileAtomically(job.out / "albedo.csv", bench::albedoCsv()); !status)
    return status;

  log_("bench: performance targets at 1920x1080");
  std::ostringstream targetCsv;
  if (Status status = targets(job, targetCsv); !status) return status;
  if (Status status = writeFileAtomically(job.out / "targets.csv", targetCsv.str()); !status)
    return status;
  std::istringstream lines(targetCsv.str());
  for (std::string line; std::getline(lines, line);) log_("bench:   " + line);
  log_("bench: wrote bench.csv, highlight.csv, blinn_rule.csv, albedo.csv and targets.csv to " +
       job.out.string());
  return success();
}

}  // namespace

Status runBench(const BenchJob& job, const std::function<void(const std::string&)>& log) {
  Bench bench(log);
  return bench.run(job);
}

}  // namespace illum
