// dismantle-read: the process in which dismantle reads an Open Inventor, VRML, STEP or IGES file
// before reading it itself (engine/io/child_reader.h), so a crash in Coin3D or Open CASCADE ends
// only this process. Started by dismantle with posix_spawn; not meant to be run by hand.
#include "engine/io/child_reader.h"

int main(int argc, char** argv) { return dismantle::readerChildMain(argc, argv); }
