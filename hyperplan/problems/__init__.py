"""Problem sets: scene classes, instance generation, MotionBenchMaker import, rendering.

- :mod:`.classes`: the class file format and its loader (nominal scene,
  variation, grasp target, per-robot placement);
- :mod:`.generate`: sampling instances of a class (``hyperplan problems generate``);
- :mod:`.mbm_import`: the published MotionBenchMaker sets as problem files
  (``hyperplan problems import-mbm``);
- :mod:`.export`: writing our problem/scene YAML and MoveIt's;
- :mod:`.render`: an offscreen picture of a problem (``hyperplan show``).
"""
