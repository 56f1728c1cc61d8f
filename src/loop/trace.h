// The trace as the paper's table 1: t, g_t, a_t, h_t, e_{t+1}, f_{t+1}, a_{t+1}, g_{t+1},
// plus the module that chose the action and where the gesture came from.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "loop/episode.h"
#include "pil/vocabulary.h"

namespace loop {

// "pointing@0.93", "thumb_up@0.88", "discard@0.41": one detection as the trace writes it
std::string detected_label(const DetectedSign& d, const pil::Vocabulary& vocab);

// writes a tab-separated table with a header line
void write_trace_tsv(std::ostream& out, const std::vector<TraceRow>& trace,
                     const pil::Vocabulary& vocab);

}  // namespace loop
