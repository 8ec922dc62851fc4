"""The virtual promastigote: body and flagellum geometry (``morphology``), beat kinematics
(``beat``, which the synthetic videos share), the cell and its meshes (``promastigote``)
and the cell frame (``frames``).

Nothing is imported here, so that a module needing only the beat (the videos) does not
load the meshing and solver code, and the workflow reruns it only when the beat changes.
"""
