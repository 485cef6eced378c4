#pragma once
// Crash-proof opening (issue 15). Coin3D and Open CASCADE parse a file with their own code before
// any check of ours can run (a binary Inventor file's counts are allocated as read; their parsers
// have faulted on mutated files: tests/fuzz/README.md). A fault there would take the whole process
// with it, and in the workbench the user's unsaved edits. So those formats are read once in a
// child process: a crash, an abort or running out of memory there becomes an InputError naming
// the file and what happened, and the session goes on. The child sends what the readers made
// (raw_assembly_codec.h) and its progress (reader_channel.h) back through a pipe, so the file is
// parsed and tessellated once; this process decodes it, trusting nothing, and builds the assembly.
// OBJ and glTF are read here directly: our parser and tinygltf's are fuzzed and bounds checked
// (engine/io/README.md).
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"
#include "engine/io/raw_assembly.h"

namespace dismantle {

// True for the formats read through Coin3D or Open CASCADE (.iv .wrl .stp .step .igs .iges).
bool readerMayCrash(const std::string& path);

// The reader program, dismantle-read (app/read/): $DISMANTLE_READER when set, else the one beside
// this executable, else the build tree's; "" when there is none.
std::string readerProgram();

// Reads the file with readRawAssembly in a new process running readerProgram() (its address
// space bounded by memoryLimit()) and returns what it read. Its progress reports and warnings go
// to options.task as they come; Cancel is polled every 20 ms and kills the child (Cancelled).
// What it prints is kept, not shown. InputError: the child's refusal (its message, as
// loadAssembly gives it), a crash ("the Open Inventor reader (Coin3D) crashed on it (Aborted,
// after printing 'malloc(): corrupted top size') ...": its last printed line), or a result that
// is not well formed ("the reader process sent a malformed result: ..."). Error when it cannot
// start.
RawAssembly readInChildProcess(const std::string& path, const LoadOptions& options);

// dismantle-read's main (reader_child.cpp): argv as readInChildProcess passes it; readRawAssembly,
// its progress, then the result or the problem as frames on the stdout it was given; exit status
// 0 read, 1 refused, 2 bad arguments.
int readerChildMain(int argc, char** argv);

// loadAssembly, reading in the child where readerMayCrash(path) and building the assembly from
// its result here: the same Assembly, bit for bit. Without a reader program it reads in this
// process and says so once on stderr.
Assembly loadAssemblyCrashProof(const std::string& path, const LoadOptions& options = {});

}  // namespace dismantle
