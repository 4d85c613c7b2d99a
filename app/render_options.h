// SPDX-License-Identifier: MIT
//
// The options of `illum render` for batches and CI: --format, --shard, --check, --update, the
// --check thresholds, --junit and --timings. Kept apart from options.cpp, which holds the rest.
#pragma once

#include "core/error.h"
#include "render/render_job.h"

#include <functional>
#include <string>

namespace illum {

// True when option is one of these (and was parsed into job), false when it is not one of
// them; an Error is a bad value, naming the option. value() fetches the option's value.
Expected<bool> parseCiRenderOption(const std::string& option,
                                   const std::function<Expected<std::string>()>& value,
                                   bool hasInlineValue, RenderJob& job);

// The checks across options, once all are parsed (--update needs --check, EXR is linear, ...).
Status checkCiRenderOptions(RenderJob& job);

// "I/N" with 1 <= I <= N: the 1-based index a CI matrix lists (GitHub's strategy.matrix).
Expected<Shard> parseShard(const std::string& text);

}  // namespace illum
