// decisions.{png,svg}: how the graph replay decided in each condition. Per condition two
// horizontal 100 % bars: the shares of Sec. II-B's branches (edge, inside Delta with no later
// edge, reach, hold), and the shares of the channel kind (joint, force, time) that set the
// L-infinity distance to the nearest node. Drawn with cairo to PNG and SVG in memory, like
// plots.h.
#pragma once

#include <array>
#include <vector>

#include "render/decision_shares.h"
#include "render/plots.h"

namespace sg {

// Segment colours (0xRRGGBB), in DecisionShares order: tests find the segments by them.
inline constexpr std::array<unsigned, 4> kBranchColours = {
    0x1a9641,  // edge: following the graph, green
    0xa6d96a,  // inside Delta, no later edge: light green
    0xfdae61,  // reach: outside Delta, orange
    0xd7191c,  // hold: no node satisfies the time rule, red
};
inline constexpr std::array<unsigned, 3> kChannelKindColours = {
    0x4575b4,  // joint angles: blue
    0x984ea3,  // forces: purple
    0x66c2a5,  // time: teal
};

// One block per row, in order; a bar whose counts sum to zero is an empty outline labelled
// "no decisions". Empty rows: a figure saying there is nothing to show.
PlotImage decision_shares_chart(const std::vector<DecisionShares>& rows);

}  // namespace sg
