// Overlay primitives (arrows, contact-graph tubes and nodes, guidelines): unit meshes placed by a
// per-instance model matrix. Shares the parts' fragment shader so lighting matches.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 iModel0;
layout(location = 3) in vec4 iModel1;
layout(location = 4) in vec4 iModel2;
layout(location = 5) in vec4 iModel3;
layout(location = 6) in vec4 iColour;

uniform mat4 uViewProj;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vColour;
flat out uint vId;
flat out uint vFlags;

void main() {
  mat4 model = mat4(iModel0, iModel1, iModel2, iModel3);
  vec4 world = model * vec4(aPosition, 1.0);
  vWorld = world.xyz;
  vNormal = transpose(inverse(mat3(model))) * aNormal;
  vColour = iColour;
  vId = 0u;
  vFlags = 4u;  // overlay: a little self-illumination so arrows read well on dark parts
  gl_Position = uViewProj * world;
}
