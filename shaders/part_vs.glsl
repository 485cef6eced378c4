// Parts: one shared mesh per part group, one instance per part (SPEC §5). The instance carries
// the part's place (group offset + explosion/animation displacement), colour and pick id.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 iOffset;
layout(location = 3) in vec4 iColour;
layout(location = 4) in uint iId;
layout(location = 5) in uint iFlags;

uniform mat4 uViewProj;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vColour;
flat out uint vId;
flat out uint vFlags;

void main() {
  vec3 world = aPosition + iOffset;
  vWorld = world;
  vNormal = aNormal;
  vColour = iColour;
  vId = iId;
  vFlags = iFlags;
  gl_Position = uViewProj * vec4(world, 1.0);
}
