// The ID buffer for Ctrl+click picking (§4.2.2): part index + 1, 0 = background.
flat in uint vId;
out uint fragId;
void main() { fragId = vId; }
