// The ground plane (ui/render/ground_plane.h): one square of two triangles around the model's
// footprint, made from gl_VertexID (no vertex buffer). uZUp picks the plane's two axes.
uniform mat4 uViewProj;
uniform vec3 uCentre;  // on the plane
uniform float uRadius;
uniform int uZUp;

out vec2 vPlane;  // position in the plane, relative to uCentre (for the fade)
out vec2 vWorld;  // the same in world coordinates of the plane's axes (for the lines)

void main() {
  const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
  vec2 p = corners[gl_VertexID] * uRadius;
  vPlane = p;
  vec3 world = uZUp != 0 ? uCentre + vec3(p.x, p.y, 0.0) : uCentre + vec3(p.x, 0.0, p.y);
  vWorld = uZUp != 0 ? world.xy : world.xz;
  gl_Position = uViewProj * vec4(world, 1.0);
}
