"""DetailMapping: meso-scale surface detail for VTK pipelines.

Texture I/O (vtkOIIOImageReader, vtkOIIOImageWriter), tangent frames, displacement and
the detail-mapping renderer, wrapped from the DetailMapping C++ modules::

    from detailmapping import vtkOIIOImageReader
"""
# VTK's own modules are loaded first: ours link against them.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .DetailMappingCore import *  # noqa: F401,F403
