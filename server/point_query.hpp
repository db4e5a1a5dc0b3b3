// The thesis's mouse tool (3.2.2, Fig. 3.12) on a kept design: for a point
// of the working image, the shape whose boundary is nearest, and in it the
// nearest point on a boundary curve, on a skeleton curve and on a skeleton
// pixel chain, with that chain pixel's feature points on both sides.
#pragma once

#include <nlohmann/json.hpp>

#include "design_store.hpp"

namespace satinflow::server {

// {"shape", "boundary": {curve, q, point, distance}, "skeleton": {curve, t,
// point, distance} | null, "chain": {chain, index, pixel, distance} | null,
// "left", "right": {pos, curve, q} | null} (docs/server-api.md).
nlohmann::json point_answer(const StoredDesign& design, Vec2 p);

}  // namespace satinflow::server
