#pragma once
// Crash-proof opening (issue 15). Coin3D and Open CASCADE parse a file with their own code before
// any check of ours can run (a binary Inventor file's counts are allocated as read; their parsers
// have faulted on mutated files: tests/fuzz/README.md). A fault there would take the whole process
// with it, and in the workbench the user's unsaved edits. So those formats are read once in a
// child process first: a crash, an abort or running out of memory there becomes an InputError
// naming the file and what happened, and the session goes on. Only a file the child read is then
// read here. OBJ and glTF are read here directly: our parser and tinygltf's are fuzzed and bounds
// checked (engine/io/README.md).
#include <string>

#include "engine/assembly/assembly.h"
#include "engine/io/load.h"

namespace dismantle {

// True for the formats read through Coin3D or Open CASCADE (.iv .wrl .stp .step .igs .iges).
bool readerMayCrash(const std::string& path);

// The reader program, dismantle-read (app/read/): $DISMANTLE_READER when set, else the one beside
// this executable, else the build tree's; "" when there is none.
std::string readerProgram();

// Reads the file with loadAssembly in a new process running readerProgram() (its address space
// bounded by memoryLimit(), options.task polled for Cancel every 20 ms: a cancel kills the child
// and throws Cancelled). Error when the process cannot be started.
// Returns "" when the child read it, else the problem: the child's InputError message, or "the
// Open Inventor reader (Coin3D) crashed on it (segmentation fault) ..." The child reports no
// progress (its TaskContext belongs to the parent).
std::string readInChildProcess(const std::string& path, const LoadOptions& options);

// dismantle-read's main: argv as readInChildProcess passes it; loadAssembly, then the problem (or
// nothing) written to the stdout it was given; exit status 0 read, 1 refused, 2 bad arguments.
int readerChildMain(int argc, char** argv);

// loadAssembly, with the child-process read first where readerMayCrash(path). Without a reader
// program it reads in this process and says so once on stderr.
Assembly loadAssemblyCrashProof(const std::string& path, const LoadOptions& options = {});

}  // namespace dismantle
