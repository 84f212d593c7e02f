# Sourced by tools/test.sh: the Debian packages the tests need, installed when missing
# (CI and developers run as root here): valgrind for tools/valgrind.sh, libclang for the
# `fmi` crate's bindgen (the third-party importer in tests/mission_fmi_crate.rs).
need=()
command -v valgrind >/dev/null || need+=(valgrind)
ldconfig -p 2>/dev/null | grep -q 'libclang' || need+=(libclang-dev)
if [ ${#need[@]} -gt 0 ]; then
  apt-get install -y "${need[@]}" >/dev/null 2>&1 || { apt-get update >/dev/null && apt-get install -y "${need[@]}" >/dev/null; }
fi
