"""Shared fixtures: the FMUs built by `cargo run --release -p fmu-build`."""
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = REPO / "target" / "fmu"


def fmu_path(model_identifier: str) -> str:
    path = FMU_DIR / f"{model_identifier}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-build` first")
    return str(path)


@pytest.fixture(scope="session")
def tensegrity_fmu() -> str:
    return fmu_path("TensegrityAerostat")


@pytest.fixture(scope="session")
def breakaway_fmu() -> str:
    return fmu_path("BreakawayAerostat")
