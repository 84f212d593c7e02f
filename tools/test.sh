#!/usr/bin/env bash
# Every test of the project: formatting, lints, Rust unit and integration tests (the C ABI
# included), a short valgrind memcheck of every model's lifecycle, the FMUs built and
# checked by fmpy, and the Python tests through fmpy.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/venv.sh
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
cargo test --workspace --release
./tools/valgrind.sh 20
cargo run --release -p fmu-build
python -m pytest -q tests/python
