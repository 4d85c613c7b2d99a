// SPDX-License-Identifier: MIT
//
// `illum bench SCENE`: the error-against-cost chart of the user's own scene.
#include "bench/bench.h"
#include "bench/chart.h"
#include "choice/measure.h"
#include "choice/model_choice.h"
#include "core/atomic_file.h"
#include "gl/render_target.h"
#include "render/renderer.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"

#include <cstdio>
#include <sstream>

namespace illum {
namespace {

std::string quoted(std::string text) {
  for (char& c : text)
    if (c == '"') c = '\'';
  return '"' + text + '"';
}

// "224", "18k": what a chart's label has room for.
std::string triangleCount(std::size_t triangles) {
  return triangles < 1000 ? std::to_string(triangles)
                          : std::to_string((triangles + 500) / 1000) + "k";
}

// Each candidate's frames in alternation with the unlit floor, as the matrix times them: a CSV
// row and a chart point each.
Status timeCandidates(const BenchJob& job, const choice::SceneUnderTest& under,
                      const choice::Measurement& measured, const choice::CostModel& costs,
                      std::ostringstream& csv, std::vector<ChartPoint>& points,
                      const std::function<void(const std::string&)>& log) {
  // Time: frames in alternation with the unlit floor, as the matrix does.
  auto target = gl::RenderTarget::create(job.width, job.height, gl::ColorFormat::Rgba8);
  if (!target) return target.error();
  const Camera camera = sceneCamera(under.sceneAt(under.tessellations.back()));
  const std::string renderer = gl::text(GL_RENDERER);
  csv << "program,tessellation,triangles,vertices,pixels,lights,predicted_ms,ms_median,ms_p10,ms_"
         "p90,"
         "rmse_levels,max_levels,unclamped_relative,flip_mean,interior_pixels,encoding,renderer\n";
  const bool severalTessellations = under.tessellations.size() > 1;
  std::size_t next = 0;
  for (double tessellation : under.tessellations) {
    const Scene variant = under.sceneAt(tessellation);
    std::size_t triangles = 0;
    for (const Draw& draw : variant.draws) triangles += variant.meshes[draw.mesh].triangleCount();
    Renderer drawer;
    drawer.upload(variant);
    for (; next < measured.candidates.size() &&
           measured.candidates[next].tessellation == tessellation;
         ++next) {
      const choice::Candidate& c = measured.candidates[next];
      if (Status status = drawer.prepare(variant, c.model); !status) return status.error();
      const Viewport all{0, 0, job.width, job.height};
      const choice::Timing timing = choice::alternate(
          [&] {
            target->bind();
            (void)drawer.draw(variant, camera, c.model, all);
          },
          [&] {
            target->bind();
            (void)drawer.drawUnlit(variant, camera, all);
          },
          job.quick ? 5 : 15);
      char row[512];
      std::snprintf(
          row, sizeof row, "%s,%g,%zu,%zu,%zu,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.6f,%.6f,%zu,%s,",
          std::string(nameOf(c.model)).c_str(), c.tessellation, triangles, c.work.vertices,
          c.work.pixels, c.work.lights, choice::predictedMs(costs, c.work, c.model), timing.medianA,
          timing.p10A, timing.p90A, c.loss.rmseLevels, c.loss.maxLevels, c.loss.relative,
          c.loss.flipMean.value_or(0.0), c.loss.pixels, job.srgb ? "srgb" : "linear");
      csv << row << quoted(renderer) << '\n';
      char label[96];
      std::snprintf(label, sizeof label, "%s%s, %s tris", std::string(nameOf(c.model)).c_str(),
                    severalTessellations ? (" x" + std::to_string(int(tessellation))).c_str() : "",
                    triangleCount(triangles).c_str());
      points.push_back({std::string(nameOf(c.model)), label, timing.medianA, c.loss.rmseLevels});
      std::snprintf(
          row, sizeof row,
          "  %-34s %7.3f ms (model %7.3f)  RMSE %6.2f levels  unclamped %6.2f%%  FLIP %.4f", label,
          timing.medianA, choice::predictedMs(costs, c.work, c.model), c.loss.rmseLevels,
          100.0 * c.loss.relative, c.loss.flipMean.value_or(0.0));
      log(row);
    }
  }
  return success();
}

}  // namespace

Status runSceneBench(const BenchJob& job, const std::function<void(const std::string&)>& log) {
  namespace fs = std::filesystem;
  auto scene = job.scene ? loadGltfScene(*job.scene) : Expected<Scene>(defaultScene());
  if (!scene) return scene.error();
  for (const std::string& warning : scene->warnings)
    log("warning: " + job.scene->string() + ": " + warning);
  const std::string stem = job.scene ? job.scene->stem().string() : "built-in";
  const fs::path csvPath = job.out / (stem + ".csv"),
                 chartPath = job.out / (stem + "-error-vs-cost.svg");
  // Never a file the scene was read from.
  std::vector<fs::path> read = scene->externalFiles;
  if (job.scene) read.push_back(*job.scene);
  for (const fs::path& input : read)
    for (const fs::path& output : {csvPath, chartPath}) {
      std::error_code ec;
      if (fs::equivalent(input, output, ec))
        return Error{ErrorKind::BadOption, output.string(),
                     "is the scene's own file; choose another --out"};
    }

  const choice::SceneUnderTest under = choice::sceneUnderTest(*scene, !job.scene);
  choice::MeasureOptions options;
  options.programs.assign(kAllShadingModels.begin(), kAllShadingModels.end());
  options.flip = true;
  log("measuring every program's error on " + stem + " at " + std::to_string(job.width) + "x" +
      std::to_string(job.height));
  auto measured = choice::measure(under, job.width, job.height, job.srgb, std::nullopt, options);
  if (!measured) return measured.error();
  auto costs = choice::measureCostModel(choice::defaultCalibrationCache());
  if (!costs) return costs.error();
  if (!costs->note.empty()) log(costs->note);
  log(std::string("cost model ") +
      (costs->fromCache ? "read from the cache (measured " : "measured ") + costs->measuredAt +
      (costs->fromCache ? ")" : "") +
      ": the predicted column is what --max-error and the viewer's auto use");

  std::ostringstream csv;
  std::vector<ChartPoint> points;
  const std::string renderer = gl::text(GL_RENDERER);
  if (Status status = timeCandidates(job, under, *measured, *costs, csv, points, log); !status)
    return status;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  Chart chart;
  chart.title = stem + ": error against cost, " + std::to_string(job.width) + "x" +
                std::to_string(job.height) + ", each material's reference per pixel";
  chart.xLabel = "frame time, ms (median of alternated frames, " + renderer + ")";
  chart.yLabel =
      std::string("RMSE, 8-bit ") + (job.srgb ? "sRGB" : "linear") + " levels (interior pixels)";
  chart.points = std::move(points);
  std::error_code ec;
  fs::create_directories(job.out, ec);
  if (Status status = writeFileAtomically(csvPath, csv.str()); !status) return status;
  if (Status status = writeFileAtomically(chartPath, svgChart(chart)); !status) return status;
  log("wrote " + csvPath.string() + " and " + chartPath.string());
  return success();
}

}  // namespace illum
