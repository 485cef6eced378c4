// Static motion blur (thesis §4.2.4.2): one resolved frame of the preview, sampled texel for
// texel. The caller's constant blend colour weights it into the accumulation target; the same
// shader copies the accumulated result back into the view's 8-bit target.
in vec2 vUv;
uniform sampler2D uFrame;
out vec4 fragColour;
void main() { fragColour = vec4(texelFetch(uFrame, ivec2(gl_FragCoord.xy), 0).rgb, 1.0); }
