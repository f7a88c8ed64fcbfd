# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Sourced by the ParaView lane's scripts: where scripts/setup.sh put ParaView 5.11's private
# root (python3-paraview unpacked, links to the installed paraview and paraview-dev), and the
# environment that runs pvpython and pvbatch from it without disturbing Debian's VTK 9.1:
#   DETAILMAPPING_PARAVIEW_ROOT  the root (default ~/.cache/detailmapping/paraview-python)
#   ParaView_DIR                 ParaView's CMake package in that root
#   PATH                         pvpython3.11 (from python3-paraview) and pvbatch, through
#                                the root: started there they find ParaView's Python modules
#                                next to themselves
#   PYTHONPATH                   ParaView's Python modules, ahead of Debian's VTK 9.1 ones in
#                                /usr/lib/python3/dist-packages, for /usr/bin/pvbatch and
#                                /usr/bin/python3 as well
#   OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM)  Open MPI's mpiexec refuses root without them
export DETAILMAPPING_PARAVIEW_ROOT="${DETAILMAPPING_PARAVIEW_ROOT:-$HOME/.cache/detailmapping/paraview-python}"
paraview_multiarch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)"
export ParaView_DIR="$DETAILMAPPING_PARAVIEW_ROOT/usr/lib/$paraview_multiarch/cmake/paraview-5.11"
export PATH="$DETAILMAPPING_PARAVIEW_ROOT/usr/bin:$PATH"
export PYTHONPATH="$DETAILMAPPING_PARAVIEW_ROOT/usr/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
unset paraview_multiarch
