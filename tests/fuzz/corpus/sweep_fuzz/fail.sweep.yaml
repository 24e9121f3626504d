# One run forced to fail (solver.max_iter 1): the batch records it and exits 3.
base: base_small.yaml
axes:
  solver.max_iter: [3000, 1]
