# Sourced by the tools/*.sh scripts: makes .venv with requirements.txt (re-installs when
# requirements.txt changes) and puts it first on PATH.
venv_dir="${VENV_DIR:-.venv}"
if [ ! -x "$venv_dir/bin/python" ]; then
  python3 -m venv "$venv_dir"
fi
stamp="$venv_dir/.requirements.sha256"
want=$(sha256sum requirements.txt | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  "$venv_dir/bin/pip" install --quiet --upgrade pip
  "$venv_dir/bin/pip" install --quiet -r requirements.txt
  echo "$want" > "$stamp"
fi
export PATH="$PWD/$venv_dir/bin:$PATH"
