# Small configuration for CI and for the notebooks executed under pytest/nbval.
resolution: test

figures:
  ch02:
    n_points: 60
