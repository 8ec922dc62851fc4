"""Mesh the undeformed virtual promastigote (cell frame) into a parquet triangle table."""

from leishsim.io import meshes_to_frame, write_table
from leishsim.runtime import snakemake_job
from leishsim.swimmer.morphology import Morphology

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    morphology = Morphology(**snakemake.params.swimmer)
    meshes = {"body": morphology.body_mesh(), "flagellum": morphology.flagellum_mesh()}
    for part, mesh in meshes.items():
        print(f"{part}: {len(mesh.faces)} triangles, area {mesh.area:.6f}, volume {mesh.volume:.6f}")
    write_table(meshes_to_frame(meshes), snakemake.output[0],
                parameters=morphology.as_dict(), sort_by=["part", "face"])
