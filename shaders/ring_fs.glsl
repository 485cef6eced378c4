// A red ring with a transparent centre, so the partition inside stays visible, edged by a thin
// dark line that keeps it readable over red actors and light backgrounds alike.
uniform vec4 uRing;  // centre x, y, radius, line width (pixels)
uniform vec4 uColour;
out vec4 fragColour;
void main() {
  float d = abs(length(gl_FragCoord.xy - uRing.xy) - uRing.z);  // distance from the ring's centre line
  float halfWidth = 0.5 * uRing.w;
  float core = 1.0 - smoothstep(halfWidth - 0.75, halfWidth + 0.75, d);
  float edge = 1.0 - smoothstep(halfWidth + 0.75, halfWidth + 2.25, d);
  vec3 colour = mix(vec3(0.05, 0.02, 0.02), uColour.rgb, core);
  float alpha = max(core * uColour.a, 0.55 * edge);
  if (alpha <= 0.0) discard;
  fragColour = vec4(colour, alpha);
}
