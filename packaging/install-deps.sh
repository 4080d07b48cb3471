#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs every build and test dependency of PostureLab from Debian 12's archive.
# Idempotent: when everything is present it prints nothing and exits 0.
# Runs as root; uses sudo only when not root.
set -euo pipefail

packages=(
  # build tools
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev lld ccache
  # engine
  libeigen3-dev libboost-dev libbox2d-dev nlohmann-json3-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  # command line (posturelab-cli and posturelab)
  libcli11-dev
  # GUI (Qt Core, Gui, Widgets, PrintSupport, Test: qt6-base-dev; Svg: qt6-svg-dev)
  qt6-base-dev qt6-base-dev-tools qt6-svg-dev libqcustomplot-dev libgl-dev
  # animated GIF export (in-process: giflib writes, libimagequant makes each frame's palette)
  libgif-dev libimagequant-dev
  # video export (posturelab-cli render: H.264 via libx264, VP9 via libvpx, in-process)
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  # tests and benchmarks (urdfdom reads the URDF export back; parallel runs sweep shards)
  libmujoco-dev libqhull-dev libbenchmark-dev liburdfdom-dev parallel
  # the interactive replay's test opens reports in a real browser (tests/cli/test_gui_replay_report.cpp)
  chromium
  # check_urdf reads the URDF export as a ROS user would (tests/engine/io/test_urdf_export)
  liburdfdom-tools
  # strace watches the atomic writes' fsync and rename calls (tests/cli/test_cli_durable_writes)
  strace
  # the Python module's memory test (python/CMakeLists.txt: test_python_memory)
  valgrind
  # the Python module (pybind11, for Debian's python3) and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest
  # examples/kp_sweep.py and Run.plot() draw with it (python/tests test both)
  python3-matplotlib
  # sweeps on Dask (python/tests/test_sweep_executor.py, examples/dask_sweep.py), the sweep
  # table and the trace as pandas frames (test_notebook.py), the stubs checked by mypy --strict
  python3-distributed python3-pandas mypy
  # the sweep as a Slurm job array, run for real on a one-node Slurm (tests/cluster)
  munge slurmctld slurmd slurm-client
  # the window's translations (cmake/Translations.cmake: lupdate, lrelease and their CMake
  # package; Qt's own German texts, qtbase_de.qm; tests/gui/test_gui_translation)
  qt6-l10n-tools qt6-tools-dev qt6-translations-l10n
  # the engine's API documentation (cmake/ApiDocs.cmake, test api_docs)
  doxygen
  # the Debian package and its checks (tests/packaging): man pages from --help, lintian,
  # the MIME database tools (update-mime-database, gio) for the scene type
  dpkg-dev desktop-file-utils appstream help2man lintian shared-mime-info libglib2.0-bin
  # each package installed into a fresh minimal Debian 12 root (tests/packaging/test_deb_install.sh)
  debootstrap
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
