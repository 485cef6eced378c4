// The ID buffer for Ctrl+click picking (§4.2.2): part index + 1, 0 = background. Context parts
// outside the focus partition (flag 8) are not drawn here, so a click reaches the working set.
flat in uint vId;
flat in uint vFlags;
out uint fragId;
void main() {
  if ((vFlags & 8u) != 0u) discard;
  fragId = vId;
}
