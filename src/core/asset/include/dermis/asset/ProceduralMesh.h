#pragma once
// Procedural meshes (plane, sphere, cube) in dermis::Mesh's conventions (Mesh.h; tangents
// as Tangents.h describes them), bounds computed.
#include "dermis/asset/Mesh.h"

namespace dermis::asset {

// A rectangle in the XY plane, centred on the origin, facing +Z (counter-clockwise seen
// from +Z): x in [−sizeX/2, sizeX/2], y in [−sizeY/2, sizeY/2] (scene units), split into
// segX × segY quads. UVs span [0, 1]²: u = 0 at −X, v = 0 at the top edge (+Y).
// Tangents are exact: (1, 0, 0, +1). Throws Error for non-positive sizes or segment
// counts outside [1, 4096].
Mesh makePlane(float sizeX, float sizeY, int segX, int segY);

// A UV sphere of `radius` scene units centred on the origin: `segments` columns around
// Y (≥ 3), `rings` rows from pole to pole (≥ 2), both ≤ 4096. u runs around the
// equator with the seam (u = 0 and u = 1, duplicated vertices) at −Z and u = 0.5 at +Z;
// v = 0 at the north pole (+Y), v = 1 at the south pole. Pole caps are single triangles
// per segment (no zero-area triangles). Tangents are exact: along +u, w = +1.
Mesh makeSphere(float radius, int segments, int rings);

// The unit cube [−0.5, 0.5]³ (scale it to a box or a slab with transform.scale): six
// flat faces with their own vertices and normals, each its own UV island in a 3 × 2
// atlas (+X, −X, +Y on the top row, −Y, +Z, −Z below, left to right),
// islands inset by 1/16 of a cell. Counter-clockwise seen from outside; exact tangents
// along +u (w = +1).
Mesh makeCube();

}  // namespace dermis::asset
