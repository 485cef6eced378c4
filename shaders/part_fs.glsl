// Shading for parts and overlays: hemisphere ambient + a camera-relative key and fill light,
// soft specular, two-sided (CAD meshes often have inconsistent winding). Colours are sRGB.
in vec3 vWorld;
in vec3 vNormal;
in vec4 vColour;
flat in uint vId;
flat in uint vFlags;

uniform vec3 uEye;
uniform vec3 uKeyDir;
uniform vec3 uFillDir;
uniform vec3 uHighlight;  // selection colour (sRGB)
uniform bool uXray;       // the x-ray pass: fragments hidden behind other parts (scene_renderer.h)
uniform vec4 uSection;    // section plane: parts keep dot(vec4(x, 1), uSection) >= 0 (zero: off)

out vec4 fragColour;

const uint kSelected = 1u;
const uint kProblem = 2u;
const uint kOverlay = 4u;

vec3 toLinear(vec3 c) { return pow(c, vec3(2.2)); }

void main() {
  if ((vFlags & kOverlay) == 0u && dot(vec4(vWorld, 1.0), uSection) < 0.0) discard;
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uEye - vWorld);
  if (dot(n, v) < 0.0) n = -n;
  vec3 base = toLinear(vColour.rgb);
  float hemi = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.20, 0.19, 0.18), vec3(0.42, 0.45, 0.50), hemi);
  float key = max(dot(n, uKeyDir), 0.0);
  float fill = max(dot(n, uFillDir), 0.0);
  vec3 h = normalize(uKeyDir + v);
  float spec = pow(max(dot(n, h), 0.0), 64.0) * 0.35;
  float facing = max(dot(n, v), 0.0);
  float rim = pow(1.0 - facing, 3.0);
  vec3 colour = base * (ambient + 0.85 * key * vec3(1.0, 0.98, 0.95) + 0.30 * fill) + vec3(spec);
  colour += base * rim * 0.25;
  if ((vFlags & kOverlay) != 0u) colour = mix(colour, base, 0.35);
  if ((vFlags & kSelected) != 0u) {
    vec3 hl = toLinear(uHighlight);
    colour = mix(colour, hl * (0.35 + 0.65 * key), 0.35) + hl * rim * 1.6;
  }
  if ((vFlags & kProblem) != 0u) colour += vec3(0.9, 0.45, 0.0) * rim * 1.4;
  if (uXray) {
    // Flat and strong enough to read through any part in front, brighter at the silhouette: the
    // part's own colour (required red) or the selection colour; the diagnosis adds its orange rim
    // as in the normal shading, so a stuck required part stays red.
    vec3 x = (vFlags & kSelected) != 0u ? toLinear(uHighlight) : base;
    x *= 0.85 + 0.6 * rim;
    if ((vFlags & kProblem) != 0u) x += vec3(0.9, 0.45, 0.0) * rim * 1.4;
    fragColour = vec4(pow(x, vec3(1.0 / 2.2)), clamp(0.62 + 0.3 * rim, 0.0, 1.0));
    return;
  }
  float alpha = vColour.a;
  // Transparent parts stay legible: silhouettes are more opaque than faces seen head-on.
  if (alpha < 1.0) alpha = clamp(mix(alpha, alpha * 3.0 + 0.15, rim), 0.0, 1.0);
  fragColour = vec4(pow(colour, vec3(1.0 / 2.2)), alpha);
}
