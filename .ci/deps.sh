#!/usr/bin/env bash
# Installs what apibrm needs on Debian 12 (as root): compiler, CMake, libraries, the LIBSVM and dlib
# peers, matplotlib for `apibrm figures`, Boost.MPI over OpenMPI for `apibrm sweep` under mpirun, and
# Universal Ctags for the function-length gate (tests/function_length.py), and pybind11, the Python
# headers, NumPy and pytest for the Python module (python/) and its tests.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends \
  build-essential cmake libeigen3-dev libboost-program-options-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libtomlplusplus-dev nlohmann-json3-dev \
  libsvm-dev libsvm-tools python3 libdlib-dev libblas-dev liblapack-dev libjpeg-dev python3-matplotlib \
  libboost-mpi-dev openmpi-bin universal-ctags \
  pybind11-dev python3-dev python3-numpy python3-pytest
