// Ground grid: a faint floor tint with thin lines, every 10th brighter, anti-aliased by their
// screen-space width; all of it fades out with the distance from the model. Lines whose cells
// shrink below a few pixels (far away, grazing angles) fade too, so the grid never shimmers.
in vec2 vPlane;
in vec2 vWorld;
uniform float uRadius;
uniform float uCell;

out vec4 fragColour;

// 1 on a line of spacing `cell` through the plane's origin, 0 between, over about one pixel.
float lines(vec2 p, float cell) {
  vec2 g = p / cell;
  vec2 w = fwidth(g);
  vec2 d = abs(fract(g - 0.5) - 0.5) / max(w, vec2(1e-6));
  float on = 1.0 - min(min(d.x, d.y), 1.0);
  // Cells under ~4 pixels: the lines would alias; fade them out.
  return on * (1.0 - smoothstep(0.12, 0.25, max(w.x, w.y)));
}

void main() {
  float r = length(vPlane) / uRadius;
  float fade = 1.0 - smoothstep(0.25, 1.0, r);
  if (fade <= 0.0) discard;
  float minor = lines(vWorld, uCell);
  float major = lines(vWorld, uCell * 10.0);
  vec3 colour = vec3(0.62, 0.66, 0.72);
  float alpha = 0.07 + 0.14 * minor + 0.26 * major;
  fragColour = vec4(colour, clamp(alpha, 0.0, 1.0) * fade);
}
