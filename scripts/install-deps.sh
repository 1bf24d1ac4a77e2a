#!/usr/bin/env bash
# Installs every Debian 12 package Parallax needs to build, run and test.
# Run as root (CI and the README's first command do). Idempotent.
set -euo pipefail
packages=(
  build-essential cmake pkg-config ninja-build
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglfw3-dev libglm-dev libhidapi-dev libtinygltf-dev libstb-dev
  libopenexr-dev libimath-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  xvfb
  libxml2-utils   # xmllint: budget_cli_test validates the JUnit output against tests/runtime/junit.xsd
  clang libclang-rt-14-dev   # libFuzzer + sanitizer runtimes: the fuzz flavour (tests/fuzz)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: need root to install: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# glTF-Validator (Node.js) for the test that checks the project's own glTF output.
# A no-op when already installed; the test skips with a message when it is absent.
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ ! -d "$repo_root/tools/node_modules/gltf-validator" ]; then
  if ! command -v npm >/dev/null 2>&1 && [ "$(id -u)" -eq 0 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends npm >/dev/null ||
      echo "install-deps: could not install npm" >&2
  fi
  if command -v npm >/dev/null 2>&1; then
    (cd "$repo_root/tools" && npm ci --no-audit --no-fund --silent) ||
      echo "install-deps: npm install of gltf-validator failed; its test will be skipped" >&2
  else
    echo "install-deps: npm not found; the glTF-Validator test will be skipped" >&2
  fi
fi
