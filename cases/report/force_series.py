"""A run's series files as the report scripts read them: a CSV file or its gzipped copy (validation/
keeps the long series gzipped), and forces.csv(.gz) as an array of its complete rows (the columns
of forces.csv: t_s, Fx, Fy, Fz, ...), a partial last row of a run still writing left out."""
import gzip
import os
import warnings

import numpy as np


def series_path(path):
    """path, or its gzipped copy path.gz where only that exists; None where neither does."""
    for candidate in (path, path + ".gz"):
        if os.path.isfile(candidate):
            return candidate
    return None


def open_series(path):
    """The text of path or of path.gz (series_path), opened for reading; FileNotFoundError without."""
    found = series_path(path)
    if found is None:
        raise FileNotFoundError(f"neither {path} nor {path}.gz exists")
    return (gzip.open if found.endswith(".gz") else open)(found, "rt", newline="", encoding="utf-8")


def complete_rows(folder):
    with open_series(os.path.join(folder, "forces.csv")) as f, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        a = np.genfromtxt(f, delimiter=",", skip_header=1, invalid_raise=False)
    return a[~np.isnan(a).any(axis=1)]
