// Motion fixtures gsbump makes itself: skinned and morphed meshes with texcoords, normals,
// authored tangents where the fixture says so, and a tangent-space normal map (a PNG made
// here), as LoadedAssets shaped the way the glTF loader reads them (nodes, skins,
// animations, instances naming their nodes), so that io::gltfText / io::glbBytes write
// them as glTF files with their motion (make_motion_fixtures) and the tests can compare
// what loads back with what was made.
//
// Conventions are gsbump's (io/asset.h): texcoord v up, images bottom row first. Every
// normal is a fixed point of the loader's normalisation (normalised in double, rounded to
// float, until it no longer changes), so positions and normals load back bit for bit.
#pragma once

#include <string>
#include <vector>

#include <gsbump/core/status.h>
#include <gsbump/io/asset.h>

namespace gsb::motion {

// The normal maps, `side` x `side` texels, +Y up (green along +v), as PNG (encoded by
// stb_image_write) with the decoded image. Both tile seamlessly.
// bumps: the height 0.6 * sin(2 pi 4u) sin(2 pi 4v) / (2 pi 4): a 4 x 4 grid of round
//        bumps and dents whose slopes reach 0.6 (31 degrees).
// bricks: 2 bricks across and 4 rows up, every other row offset by half a brick, with
//        bevelled edges into mortar grooves.
io::LoadedTexture bumpsNormalMap(int side = 128);
io::LoadedTexture bricksNormalMap(int side = 128);

// Joint and node layout of both skinned fixtures: node 0 draws the mesh with skin 0 (a
// root without a transform, as glTF wants a skinned mesh's node), node 1 'root' is the
// joint at y = 0, node 2 'child' (child of 1, translation (0, 1, 0)) the joint at y = 1;
// skin 0 has joints {1, 2} and inverse bind matrices the exact inverses of their bind
// worlds (identity; translation (0, -1, 0)). Each vertex is weighted by its height y:
// t = clamp((y - 0.6) / 0.8, 0, 1), the child joint by t and the root by 1 - t (one
// joint with weight 1 where t is 0 or 1, unused slots joint 0 with weight 0).
constexpr int kTubeAround = 32, kTubeAlong = 32;
constexpr float kTubeRadius = 0.25f, kTubeLength = 2.0f;

// A cylinder along +Y (radius 0.25, y in [0, 2], 32 segments around x 32 along), open at
// both ends: u = theta / 2 pi around (the seam column at theta = 0 duplicated, u = 0 and
// u = 1), v = y / 2 along. Position (r cos theta, y, -r sin theta), normal (cos theta, 0,
// -sin theta), tangent (-sin theta, 0, -cos theta, +1) (the unit dP/du). Normal map:
// bumps. Animations, each rotating the child joint about +Z from 0 degrees at t = 0 to
// 120 degrees at t = 1 with keys at 0, 0.25, 0.5, 0.75 and 1 (30 degrees apart):
// "Bend" LINEAR (slerped between keys), "BendStep" STEP, "BendCubic" CUBICSPLINE whose
// in- and out-tangents are the derivative of the uniform rotation, dq/dt = (0, 0,
// cos(a/2), -sin(a/2)) * omega / 2 with omega = 2 pi / 3 rad/s, so it follows the same
// rotation between keys up to the normalisation.
io::LoadedAsset skinnedTube();

// The same tube, skin and joints with mirrored UV islands: the half theta in [0, pi] has
// u = theta / pi, the half theta in [pi, 2 pi] reuses the same texture mirrored, u = (2 pi
// - theta) / pi; the vertices are split along both mirror lines (theta = 0 and pi), where
// the tangent flips: (-sin theta, 0, -cos theta, +1) on the first island, (sin theta, 0,
// cos theta, -1) on the mirrored one. Normal map: bricks. Animation "Bend" (LINEAR, as
// the tube's).
io::LoadedAsset mirroredSkinned();

// A plane z = 0 over [-1, 1]^2, 24 x 24 cells (25 x 25 vertices), u = (x + 1) / 2, v =
// (y + 1) / 2, normal +Z, drawn by node 0 'plane' (no transform, no skin), with two morph
// targets, each with POSITION and NORMAL deltas to the analytic surface at full weight:
// 0 "bump": z = 0.4 exp(-(x^2 + y^2) / 0.25), a bump rising along the normal;
// 1 "twist": each row turned about the Y axis by phi = (pi / 4) y, (x, y, 0) -> (x cos
//   phi, y, -x sin phi).
// With `tangentDeltas`, the part has authored tangents (1, 0, 0, +1) and each target
// TANGENT deltas: the unit dS/du of the morphed surface S at full weight minus the base
// tangent ((1, 0, f_x) normalised for the bump, (cos phi, 0, -sin phi) for the twist).
// That vector is already perpendicular to the morphed normal, so it is what MikkTSpace's
// Gram-Schmidt of dP/du against the normal gives for a fine tessellation of S; it is
// analytic per vertex rather than averaged over the faces around it. Without, neither.
// mesh.weights are zero; animation "Morph" (LINEAR) takes both weights from 0 at t = 0
// to 1 at t = 0.5 and back to 0 at t = 1. Normal map: bumps.
io::LoadedAsset morphPlane(bool tangentDeltas);

// What make_motion_fixtures writes, in order: tube.gltf, tube.glb (skinnedTube),
// mirrored.gltf (mirroredSkinned), morph_tangents.gltf (morphPlane(true)),
// morph_no_tangents.gltf (morphPlane(false)).
struct FixtureFile {
  std::string name;
  std::string bytes;
};
Result<std::vector<FixtureFile>> fixtureFiles();

}  // namespace gsb::motion
