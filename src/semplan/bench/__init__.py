"""The benchmarks' shared code: the pipeline's figures against their targets, the PyBullet floor, and
how much two processes making runs at once slow each other."""
