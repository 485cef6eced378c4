// The CUDA backend's plumbing: registration, device query, `--backend auto|cuda` choice, the
// error header and the device buffer. Runs everywhere; the device parts skip loudly without a GPU.
#include <doctest/doctest.h>

#ifdef DISMANTLE_HAS_CUDA

#include <vector>

#include "engine/core/error.h"
#include "engine/preprocess/backend.h"
#include "gpu/cuda_backend.h"
#include "gpu/cuda_check.h"
#include "gpu/device_buffer.h"
#include "gpu_available.h"

using namespace dismantle;

namespace {

PreprocessStages fakeCpuStages() {
  PreprocessStages s;
  s.blocking = [](const Assembly&, StaticInfo&, TaskContext&) {};
  return s;
}

}  // namespace

TEST_CASE("cuda backend: device status is reported, and skipped device tests say so") {
  const std::string reason = gpu::cudaUnavailableReason();
  if (reason.empty()) {
    MESSAGE("CUDA device: " << gpu::describeCudaDevice());
  } else {
    MESSAGE("SKIPPED: every CUDA device test in test_gpu is skipped on this machine: " << reason);
    WARN_MESSAGE(false, "no CUDA device: GPU results are NOT checked by this run");
    CHECK(reason.find("cudaGetDeviceCount") != std::string::npos);
  }
}

TEST_CASE("cuda backend: registered, auto falls back to cpu with a note, cuda without a device is an error") {
  gpu::registerCudaBackend();
  gpu::registerCudaBackend();  // idempotent
  const std::vector<std::string> names = registeredPreprocessBackends();
  CHECK(std::count(names.begin(), names.end(), "cuda") == 1);
  const PreprocessStages cpu = fakeCpuStages();
  const std::string reason = gpu::cudaUnavailableReason();
  if (!reason.empty()) {
    const BackendChoice autoChoice = chooseBackend("auto", cpu);
    CHECK(autoChoice.name == "cpu");
    CHECK(autoChoice.note.find("cuda: " + reason) != std::string::npos);
    CHECK_THROWS_WITH_AS(chooseBackend("cuda", cpu), doctest::Contains("--backend cuda is not usable"), Error);
  } else {
    const BackendChoice autoChoice = chooseBackend("auto", cpu);
    CHECK(autoChoice.name == "cuda");
    CHECK(autoChoice.note.empty());
    const BackendChoice c = chooseBackend("cuda", cpu);
    CHECK(c.name == "cuda");
    REQUIRE(c.stages.blocking);
    using Stage = void (*)(const Assembly&, StaticInfo&, TaskContext&);
    const Stage* stage = c.stages.blocking.target<Stage>();
    REQUIRE(stage != nullptr);
    CHECK((*stage == &gpu::computeBlockingCuda));
  }
  CHECK(chooseBackend("cpu", cpu).name == "cpu");
  unregisterPreprocessBackend("cuda");
}

TEST_CASE("cuda_check: a failing call becomes an Error naming the file, line and call") {
  // Device 9999 never exists; without a driver the call fails too (cudaErrorInsufficientDriver).
  try {
    DISMANTLE_CUDA_CHECK(cudaSetDevice(9999));
    FAIL("cudaSetDevice(9999) did not fail");
  } catch (const Error& e) {
    const std::string m = e.what();
    CHECK(m.find("backend_test.cpp:") != std::string::npos);
    CHECK(m.find("cudaSetDevice(9999) failed") != std::string::npos);
  }
  (void)cudaGetLastError();
}

TEST_CASE("device buffer: upload, move, download round trip" * doctest::skip(!gputest::cudaUsable())) {
  std::vector<double> host(1000);
  for (std::size_t i = 0; i < host.size(); ++i) host[i] = 0.5 + static_cast<double>(i) * 1.25;
  gpu::DeviceBuffer<double> a(host);
  CHECK(a.size() == host.size());
  gpu::DeviceBuffer<double> b(std::move(a));
  CHECK(a.empty());
  CHECK(a.data() == nullptr);
  gpu::DeviceBuffer<double> c;
  c = std::move(b);
  CHECK(c.download() == host);
  c.fillBytes(0xff);
  const std::vector<double> poisoned = c.download();
  CHECK(poisoned[0] != host[0]);
  c.allocate(10);  // shrinks the view, keeps the allocation
  CHECK(c.size() == 10);
  CHECK_THROWS_AS(c.download(host.data(), 11), Error);
}

#else  // built without CUDA (DISMANTLE_WITH_CUDA=OFF or no nvcc): say so, never pass silently
TEST_CASE("SKIPPED: backend_test.cpp needs a build with CUDA (DISMANTLE_WITH_CUDA=ON)") {
  MESSAGE("SKIPPED: test_gpu was built without the CUDA backend; no GPU result is checked");
  WARN_MESSAGE(false, "built without CUDA");
}
#endif
