// The packed form of ShadeIn (GSB_PACKED_OUTPUTS: tangent_setup.geom to shade.frag): the
// 5 + 3 * GSB_LIGHT_COUNT floats of uv, viewTs and lightTs in order, in the fewest vec4
// slots (3 for two lights, against 2 + GSB_LIGHT_COUNT slots unpacked); the unused tail
// of the last slot is 0. Interpolation is per component, so the fragment stage unpacks
// the same values as the unpacked interface delivers. GPU-only: no C++ twin (the CPU
// reference shades from the frames, not from this interface).
const int kShadeFloats = 5 + 3 * GSB_LIGHT_COUNT;
#define GSB_SHADE_SLOTS ((5 + 3 * GSB_LIGHT_COUNT + 3) / 4)

void packShadeIn(vec2 uv, vec3 viewTs, vec3 lightTs[GSB_LIGHT_COUNT], out vec4 slots[GSB_SHADE_SLOTS]) {
  float f[4 * GSB_SHADE_SLOTS];
  for (int i = kShadeFloats; i < 4 * GSB_SHADE_SLOTS; ++i) f[i] = 0.0;
  f[0] = uv.x, f[1] = uv.y;
  f[2] = viewTs.x, f[3] = viewTs.y, f[4] = viewTs.z;
  for (int k = 0; k < GSB_LIGHT_COUNT; ++k) f[5 + 3 * k] = lightTs[k].x, f[6 + 3 * k] = lightTs[k].y, f[7 + 3 * k] = lightTs[k].z;
  for (int s = 0; s < GSB_SHADE_SLOTS; ++s) slots[s] = vec4(f[4 * s], f[4 * s + 1], f[4 * s + 2], f[4 * s + 3]);
}

void unpackShadeIn(vec4 slots[GSB_SHADE_SLOTS], out vec2 uv, out vec3 viewTs, out vec3 lightTs[GSB_LIGHT_COUNT]) {
  float f[4 * GSB_SHADE_SLOTS];
  for (int s = 0; s < GSB_SHADE_SLOTS; ++s) f[4 * s] = slots[s].x, f[4 * s + 1] = slots[s].y, f[4 * s + 2] = slots[s].z, f[4 * s + 3] = slots[s].w;
  uv = vec2(f[0], f[1]);
  viewTs = vec3(f[2], f[3], f[4]);
  for (int k = 0; k < GSB_LIGHT_COUNT; ++k) lightTs[k] = vec3(f[5 + 3 * k], f[6 + 3 * k], f[7 + 3 * k]);
}
