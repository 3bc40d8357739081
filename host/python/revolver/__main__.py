# SPDX-License-Identifier: MIT
"""`python -m revolver`: the package's version and where it is, for a quick check."""
import revolver

print(f"revolver {revolver.__version__} (driver API {revolver.API_VERSION}) in "
      f"{revolver.__path__[0]}")
