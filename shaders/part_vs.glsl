// Parts: one shared mesh per part group, one instance per part (SPEC §5). The instance carries
// the part's place (group offset), its explosion/animation displacement, colour and pick id.
// uTravel scales the displacement: 1 shows it whole, the motion blur's frame i of N uses i/N
// (L_i = i/N·L_F + (1 − i/N)·L_I, thesis §4.2.4.2) without re-uploading the instances.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 iOffset;
layout(location = 3) in vec4 iColour;
layout(location = 4) in uint iId;
layout(location = 5) in uint iFlags;
layout(location = 6) in vec3 iDisplacement;

uniform mat4 uViewProj;
uniform float uTravel;

out vec3 vWorld;
out vec3 vNormal;
out vec4 vColour;
flat out uint vId;
flat out uint vFlags;

void main() {
  vec3 world = aPosition + iOffset + uTravel * iDisplacement;
  vWorld = world;
  vNormal = aNormal;
  vColour = iColour;
  vId = iId;
  vFlags = iFlags;
  gl_Position = uViewProj * vec4(world, 1.0);
}
