// Vertical gradient with a soft vignette behind the assembly.
in vec2 vUv;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 fragColour;
void main() {
  vec3 c = mix(uBottom, uTop, smoothstep(0.0, 1.0, vUv.y));
  vec2 d = vUv - vec2(0.5);
  c *= 1.0 - 0.25 * dot(d, d);
  fragColour = vec4(c, 1.0);
}
