#include "render/graphviz_readback.h"

namespace sg {

NodePlacement placement_of(Agnode_t* node, NodeId id) {
  constexpr double kPointsPerInch = 72.0;
  NodePlacement p;
  p.id = id;
  p.centre = {ND_coord(node).x, ND_coord(node).y};
  p.width = ND_width(node) * kPointsPerInch;
  p.height = ND_height(node) * kPointsPerInch;
  return p;
}

EdgeCurve curve_of(Agedge_t* edge, NodeId from, NodeId to) {
  EdgeCurve c;
  c.from = from;
  c.to = to;
  const splines* spl = ED_spl(edge);
  if (!spl || spl->size < 1) return c;
  const bezier& piece = spl->list[0];
  c.bezier.reserve(piece.size);
  for (int i = 0; i < piece.size; ++i) c.bezier.push_back({piece.list[i].x, piece.list[i].y});
  if (piece.eflag) {
    c.has_arrow_tip = true;
    c.arrow_tip = {piece.ep.x, piece.ep.y};
  }
  return c;
}

LayoutBox bounds_of(Agraph_t* graph) {
  const boxf bb = GD_bb(graph);
  return {bb.LL.x, bb.LL.y, bb.UR.x, bb.UR.y};
}

}  // namespace sg
