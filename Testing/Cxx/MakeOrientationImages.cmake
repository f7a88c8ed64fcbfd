# SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
# SPDX-License-Identifier: BSD-3-Clause
# Writes the orientation test's pictures with oiiotool: 5x3, transparent black but for four
# opaque corners and a half-transparent centre.
# Usage: cmake -DOIIOTOOL=<oiiotool> -DOUT=<prefix> -P MakeOrientationImages.cmake
function (oiiotool)
  execute_process(COMMAND "${OIIOTOOL}" ${ARGN} RESULT_VARIABLE result)
  if (NOT result EQUAL 0)
    string(REPLACE ";" " " shown "${ARGN}")
    message(FATAL_ERROR "oiiotool ${shown} failed: ${result}")
  endif ()
endfunction ()

set(corners
  --create 5x3 4
  --fill:color=0.2,0.4,0.6,1 1x1+0+0
  --fill:color=1,0,0,1 1x1+4+0
  --fill:color=0,1,0,1 1x1+0+2
  --fill:color=0,0,1,1 1x1+4+2
  --fill:color=0,0,0,0.6 1x1+2+1)
oiiotool(${corners} -d uint8 -o "${OUT}.png")
oiiotool(${corners} -d uint16 -o "${OUT}.tif")
oiiotool(${corners} -d half -o "${OUT}.exr")
oiiotool(${corners} -d uint8 -o "${OUT}.tga")
oiiotool(${corners} --ch R,G,B -d uint8 -o "${OUT}.ppm")
oiiotool(--pattern checker:width=2:height=2 8x8 3 -d uint8 -otex "${OUT}-mip.tx")
oiiotool("${OUT}.tif" --create 2x2 1 --siappend -o "${OUT}-multi.tif")
