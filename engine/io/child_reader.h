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

// Reads the file with loadAssembly in a forked child (its address space bounded by memoryLimit(),
// options.task polled for Cancel every 20 ms: a cancel kills the child and throws Cancelled).
// Returns "" when the child read it, else the problem: the child's InputError message, or "the
// Open Inventor reader (Coin3D) crashed on it (segmentation fault) ..." The child reports no
// progress (its TaskContext belongs to the parent).
std::string readInChildProcess(const std::string& path, const LoadOptions& options);

// loadAssembly, with the child-process read first where readerMayCrash(path).
Assembly loadAssemblyCrashProof(const std::string& path, const LoadOptions& options = {});

}  // namespace dismantle
