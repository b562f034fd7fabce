"""A run's forces.csv(.gz) as an array of its complete rows (the columns of forces.csv: t_s, Fx,
Fy, Fz, ...), for the report scripts that recompute statistics from it; a partial last row of a run
still writing is left out."""
import gzip
import os
import warnings

import numpy as np


def complete_rows(folder):
    path = os.path.join(folder, "forces.csv.gz")
    path = path if os.path.exists(path) else os.path.join(folder, "forces.csv")
    with (gzip.open if path.endswith(".gz") else open)(path, "rt") as f, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a = np.genfromtxt(f, delimiter=",", skip_header=1, invalid_raise=False)
    return a[~np.isnan(a).any(axis=1)]
