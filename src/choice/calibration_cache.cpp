// SPDX-License-Identifier: MIT
#include "choice/calibration_cache.h"

#include "core/atomic_file.h"
#include "core/file_read.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <utility>
#include <vector>

namespace illum::choice {

// The cache's text: empty where there is no file yet, nothing where the cache cannot be used.
// Only a regular file is read (opened without blocking): a FIFO there would block, a device
// never end, a folder throw. Such a thing is passed over with one warning, measured afresh,
// and not written over.
std::optional<std::string> cacheText(const std::filesystem::path& file) {
  constexpr std::uintmax_t kMaxCacheBytes = 16u << 20;
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec))) return std::string();
  auto bytes = readRegularFile(file, kMaxCacheBytes);
  if (bytes) return std::move(bytes.value());
  static std::vector<std::string> warned;
  if (std::find(warned.begin(), warned.end(), file.string()) == warned.end()) {
    warned.push_back(file.string());
    std::fprintf(
        stderr,
        "illum: warning: %s; the --max-error cache is passed over: measured afresh, "
        "nothing cached\n",
        displayText(bytes.error().line().substr(std::string("illum: error: ").size())).c_str());
  }
  return std::nullopt;
}

// Both files of the cache can be read (or are not there yet) and illum's folder can be made in
// a cache root that exists; otherwise (said once, by cacheText or here) nothing is cached.
bool cacheUsable(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::path folder = file.parent_path();
  if (!std::filesystem::is_directory(folder, ec) &&
      (std::filesystem::exists(std::filesystem::symlink_status(folder, ec)) ||
       !std::filesystem::is_directory(folder.parent_path(), ec))) {
    static bool warned = false;
    if (!std::exchange(warned, true))
      std::fprintf(stderr,
                   "illum: warning: %s: no folder for the --max-error cache (its root is missing, "
                   "or it is not a folder); measured afresh, nothing cached\n",
                   displayText(folder.string()).c_str());
    return false;
  }
  return cacheText(file) && cacheText(folder / "cost-model.csv");
}

bool sane(double value, double most) {
  return std::isfinite(value) && value >= 0.0 && value <= most;
}

bool positive(double value, double most) {
  return sane(value, most) && value > 0.0;
}

std::optional<Measurement> cached(const std::filesystem::path& file, const std::string& key,
                                  std::size_t expected) {
  Measurement measurement;
  const auto text = cacheText(file);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string rowKey, when, model;
    std::getline(fields, rowKey, ',');
    if (rowKey != key) continue;
    std::getline(fields, when, ',');
    std::getline(fields, model, ',');
    const auto named = shadingModelNamed(model);
    if (!named || !programInfo(*named).choosable) continue;
    Candidate c;
    c.model = *named;
    char comma = 0;
    if (fields >> c.tessellation >> comma >> c.work.triangles >> comma >> c.work.vertices >>
        comma >> c.work.pixels >> comma >> c.work.lights >> comma >> c.loss.rmseLevels >> comma >>
        c.loss.maxLevels >> comma >> c.loss.relative >> comma >> c.loss.pixels) {
      // A row edited or corrupted into nonsense is measured again, not believed.
      if (!sane(c.loss.rmseLevels, 255.0) || !sane(c.loss.maxLevels, 255.0) ||
          !sane(c.loss.relative, 1e6) || !sane(c.tessellation, 64.0))
        return std::nullopt;
      measurement.candidates.push_back(c);
      measurement.measuredAt = when;
    }
  }
  if (measurement.candidates.size() != expected) return std::nullopt;
  measurement.fromCache = true;
  return measurement;
}

// Other scenes, sizes and drivers stay cached; the key's old rows (a model that no longer holds,
// losses that made no sense) go. The whole file is replaced at once. Best effort. Only illum's
// own folder is made: a cache root that does not exist (a HOME that is gone) is not created.
void replaceInCache(const std::filesystem::path& file, const std::string& key,
                    const std::string& rows) {
  const auto old = cacheText(file);
  if (!old) return;
  std::string kept;
  std::istringstream in(*old);
  for (std::string line; std::getline(in, line);)
    if (line.compare(0, key.size() + 1, key + ",") != 0) kept += line + "\n";
  std::error_code ec;
  std::filesystem::create_directory(file.parent_path(), ec);
  (void)writeFileAtomically(file, kept + rows);
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

std::optional<std::filesystem::path> defaultCalibrationCache() {
  if (const char* cache = std::getenv("XDG_CACHE_HOME"); cache && *cache)
    return std::filesystem::path(cache) / "illum" / "choice.csv";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "illum" / "choice.csv";
  return std::nullopt;
}

std::optional<std::filesystem::path> usableCalibrationCache(
    const OutputPlan& reads, const std::function<void(const std::string&)>& warn) {
  const auto cache = defaultCalibrationCache();
  if (!cache) return cache;
  for (const std::filesystem::path& file : {*cache, cache->parent_path() / "cost-model.csv"})
    if (Status status = reads.checkWrite(file, "the --max-error cache"); !status) {
      warn("warning: " + status.error().message +
           "; the --max-error cache is passed over: measured afresh, nothing cached");
      return std::nullopt;
    }
  return cache;
}

}  // namespace illum::choice
