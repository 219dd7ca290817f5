"""Files in and out: meshes, problem files, results and pictures.

A user's mesh (:mod:`~weingarten.io.meshes`), a COMPAS or jax_fdm force-density network
(:mod:`~weingarten.io.networks`), a relaxation problem file
(:mod:`~weingarten.io.relax_problem`: a mesh and its rules, TOML or JSON), a design problem file
(:mod:`~weingarten.io.design_problem`, JSON), results as JSON, OBJ and VTU
(:mod:`~weingarten.io.output`) and pictures (:mod:`~weingarten.io.plot`, PNG and SVG).
"""
