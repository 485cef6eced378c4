// The highlighting billboard of the animation view (§4.2.5.4): a screen-aligned square around a
// ring, given in framebuffer pixels; no vertex buffer.
uniform vec4 uRing;      // centre x, y, radius, line width (pixels, framebuffer coordinates)
uniform vec4 uViewport;  // x, y, width, height of the viewport (pixels)
void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  vec2 pixel = uRing.xy + corner * (uRing.z + uRing.w + 3.0);
  gl_Position = vec4((pixel - uViewport.xy) / uViewport.zw * 2.0 - 1.0, 0.0, 1.0);
}
