// SPDX-License-Identifier: MIT
//
// The --max-error cache's files (choice.csv: each scene's measured losses; cost-model.csv: the
// machine's cost model), inside choice/. Only regular files are read or replaced, nothing is
// believed that makes no sense, and no folder is made outside the cache root.
#pragma once

#include "choice/model_choice.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace illum::choice {

// The file's text: empty where there is no file yet, nothing where it cannot be used (said
// once on stderr).
std::optional<std::string> cacheText(const std::filesystem::path& file);
// Both files readable (or not there yet) in a folder illum may make; said once when not.
bool cacheUsable(const std::filesystem::path& file);
// A finite value from 0 to most: what a cached number must be to be believed.
bool sane(double value, double most);
// A finite value above 0, at most `most`: a cost, which is never free.
bool positive(double value, double most);
// The losses cached for `key`, when the file holds all `expected` candidates and each is sane.
std::optional<Measurement> cached(const std::filesystem::path& file, const std::string& key,
                                  std::size_t expected);
// Puts rows in the file in place of those of the same key, replacing the file whole. Best
// effort.
void replaceInCache(const std::filesystem::path& file, const std::string& key,
                    const std::string& rows);
// "2026-12-25 09:40 UTC": when a measurement was made.
std::string utcNow();

}  // namespace illum::choice
