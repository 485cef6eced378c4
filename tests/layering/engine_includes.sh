#!/bin/sh
# The engine stays pure C++ (ARCHITECTURE.md, layout): nothing under engine/ includes from ui/,
# gpu/ or app/, nor GL, EGL, glad, GLFW, Dear ImGui or CUDA headers, and no CUDA source lives
# there. CMake's target order keeps link dependencies right; this keeps the headers right, which
# a link would not catch (a header-only include compiles wherever the include path allows it).
#   engine_includes.sh DIR          lists every offending line of DIR, fails when there is one
#   engine_includes.sh --self-test  fails unless every kind of offending include is caught
set -u

forbidden='^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([.][.]/)*(ui/|gpu/|app/|GL/|GLES[0-9]*/|EGL/|KHR/|glad/|GLFW/|imgui|implot|backends/imgui|cuda|cub/|thrust/|curand|cublas|cufft|cusparse|nvrtc|optix|device_launch_parameters|vector_types[.]h|[^">]*[.]cuh[">])'

check() {
  found=$(grep -rnE --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.cc' --include='*.inl' \
    "$forbidden" "$1")
  cuda_sources=$(find "$1" -name '*.cu' -o -name '*.cuh')
  if [ -n "$found$cuda_sources" ]; then
    [ -n "$found" ] && printf '%s\n' "$found"
    [ -n "$cuda_sources" ] && printf '%s: CUDA source under engine/ (it belongs in gpu/)\n' $cuda_sources
    return 1
  fi
  return 0
}

if [ "${1:-}" = "--self-test" ]; then
  dir=$(mktemp -d) || exit 1
  trap 'rm -rf "$dir"' EXIT
  mkdir -p "$dir/plan"
  echo '#include <vector>' > "$dir/plan/clean.h"
  echo '#include "engine/plan/planner.h"' >> "$dir/plan/clean.h"
  check "$dir" > /dev/null || { echo "self-test: a clean folder was refused"; exit 1; }
  for bad in '"ui/render/camera.h"' '"gpu/cuda_check.h"' '"app/commands.h"' '"../ui/panels/panel.h"' \
             '<GL/gl.h>' '<EGL/egl.h>' '<glad/gl.h>' '<GLFW/glfw3.h>' '<imgui.h>' '"imgui_internal.h"' \
             '<cuda_runtime.h>' '<cub/cub.cuh>' '<thrust/sort.h>' '"kernels.cuh"'; do
    echo "  #  include $bad" > "$dir/plan/bad.cpp"
    if check "$dir" > /dev/null; then echo "self-test: missed #include $bad"; exit 1; fi
  done
  rm "$dir/plan/bad.cpp"
  touch "$dir/plan/kernel.cu"
  if check "$dir" > /dev/null; then echo "self-test: missed a .cu file"; exit 1; fi
  echo "self-test: every forbidden include is caught"
  exit 0
fi

check "${1:?usage: engine_includes.sh DIR | --self-test}" || { echo "engine/ must not include these (ARCHITECTURE.md, layout)"; exit 1; }
echo "engine/ includes nothing from ui/, gpu/, app/, GL, ImGui, GLFW or CUDA"
