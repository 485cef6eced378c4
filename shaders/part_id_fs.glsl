// The ID buffer for Ctrl+click picking (§4.2.2): part index + 1, 0 = background. Context parts
// outside the focus partition (flag 8) are not drawn here, so a click reaches the working set.
in vec3 vWorld;
flat in uint vId;
flat in uint vFlags;
uniform vec4 uSection;  // as part_fs.glsl: what the section plane cut away is not picked
out uint fragId;
void main() {
  if ((vFlags & 8u) != 0u) discard;
  if (dot(vec4(vWorld, 1.0), uSection) < 0.0) discard;
  fragId = vId;
}
