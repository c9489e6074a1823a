"""Measurement datasets, planar and 3-D (docs/dataset-format.md; the contract:
shared/spec/dataset.md): load, validate, write."""

from flexjac.dataset.common import DatasetError, is_3d_header, refuse_3d_header
from flexjac.dataset.planar import (
    REQUIRED_COLUMNS,
    WRENCH_COLUMNS,
    Dataset,
    load_dataset,
    unwrap_angles,
    write_dataset,
)
from flexjac.dataset.threed import (
    QUATERNION_NORM_TOL,
    REQUIRED_COLUMNS_3D,
    WRENCH_COLUMNS_3D,
    Dataset3D,
    load_dataset_3d,
)

__all__ = ["QUATERNION_NORM_TOL", "REQUIRED_COLUMNS", "REQUIRED_COLUMNS_3D", "WRENCH_COLUMNS",
           "WRENCH_COLUMNS_3D", "Dataset", "Dataset3D", "DatasetError", "is_3d_header",
           "load_dataset", "load_dataset_3d", "refuse_3d_header", "unwrap_angles", "write_dataset"]
