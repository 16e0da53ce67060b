#pragma once
// How short a node move may make the edges at the moved node.

namespace quadsplit::detail {

/// A guarded move (smoothing optimisation, clean-up polish) may shorten the
/// edges at the moved node only down to this fraction of their mean length
/// (an edge already shorter may not shrink). The corner sines these moves
/// maximise do not see edge lengths: without the floor a search walks a node
/// onto a neighbour and leaves a quad with an edge 1e-6 of its others, a
/// triangle in disguise whose corner angles look fine.
constexpr double kMinEdgeFraction = 0.25;

}  // namespace quadsplit::detail
