#pragma once
// The config's presets (docs/algorithms.md "Presets"): the starting point every key of a
// config file is applied on.
//   seed     the seed report's algorithms exactly as it describes them: the 0.5 m cone model,
//            the seed's map weighting, threshold resampling, synchronising to the best map,
//            breadth-first nodes visited in BFS order and swept in full. The mapping options'
//            value-initialised defaults are this preset's; the exploration's are the default's.
//   default  what maps best on the built-in arenas and the flat (tools/experiments/README.md):
//            the long-range beam and arc model, scan-matched poses, tempered sweep
//            likelihoods carried over sweeps, systematic resampling on N_eff, the sweep's
//            turning given motion noise, the robot synchronised to the weighted mean pose; the
//            frontier strategy, nearest-first routes, sweeps only where they pay
//            (explore_options.h).

#include <optional>
#include <string>

#include "server/session/session_options.h"

namespace nxtmap {

// The options of `preset` before any key of a config file.
SessionOptions PresetOptions(Preset preset);

const char* ToString(Preset preset);
std::optional<Preset> ParsePreset(const std::string& name);

}  // namespace nxtmap
