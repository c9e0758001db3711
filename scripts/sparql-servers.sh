#!/usr/bin/env bash
# Installs and runs the SPARQL 1.1 servers a shared knowledge base can live on (issue 14):
# Oxigraph server (PyPI package `oxigraph`, in a venv of its own) and Virtuoso Open Source 7
# (Debian package `virtuoso-opensource`). A server is a private instance: its own data
# directory, listening on 127.0.0.1 only, on free ports, run as a plain background process (no
# system service, nothing under /var/lib).
#
#   bash scripts/sparql-servers.sh install [oxigraph|virtuoso|all]   idempotent; quiet when there
#   bash scripts/sparql-servers.sh start oxigraph|virtuoso DIR [--read-only]
#   bash scripts/sparql-servers.sh stop DIR
#
# `start` installs what is missing, starts the server on DIR (created; its data persists there,
# so a restart on the same DIR finds the same triples at the same ports), waits until it answers a query, and
# prints one line of shell assignments, also written to DIR/server.env:
#   kind=oxigraph pid=N query=URL update=URL store=URL [user=U password=P auth_query=URL ...]
# The URLs are those of the SPARQL 1.1 Protocol (query), Update and Graph Store protocols.
#
# Oxigraph: `oxigraph serve --location DIR --bind 127.0.0.1:PORT`; endpoints /query, /update,
# /store; no authentication (`--read-only` runs `oxigraph serve-read-only`, whose /update
# answers an error). In front of it, as Oxigraph server is deployed where it needs users, an
# nginx (Debian package nginx-light) on a second free port with HTTP basic authentication
# (`auth_basic`, the user `howmodels` with a random password, stored hashed in DIR/htpasswd)
# proxying every request to it: auth_query, auth_update and auth_store of the start line.
#
# Virtuoso: `virtuoso-t +foreground +configfile DIR/virtuoso.ini`, the ini written here from the
# package's template with DIR's files and two free ports (SQL and HTTP). Its anonymous endpoint
# /sparql is read-only until the role SPARQL_UPDATE is granted to the user "SPARQL"; on this
# private loopback instance the script grants it (`GRANT SPARQL_UPDATE TO "SPARQL"`, run with
# isql-vt as dba), so /sparql takes updates and /sparql-graph-crud is the Graph Store. With
# `--read-only` the grant is left out. It also creates the user `howmodels` with the SPARQL_UPDATE
# role and a random password (written to DIR/server.env, mode 600, never to the repository) for
# the authenticated endpoints /sparql-auth and /sparql-graph-crud-auth, which take HTTP digest
# authentication. The dba password of the fresh database is replaced by a random one too.
# ResultSetMaxRows (the package's default cuts SELECT answers at 10000 rows) is raised to
# 100000000. The instance is meant for tests and single users on one machine; for a shared
# deployment use the system service and its own users.
#
# Environment: HOWMODELS_SPARQL_VENV (default $HOME/.cache/howmodels/sparql-venv), the venv of
# Oxigraph server.
set -euo pipefail

venv="${HOWMODELS_SPARQL_VENV:-$HOME/.cache/howmodels/sparql-venv}"
oxigraph_bin="$venv/bin/oxigraph"
virtuoso_bin=/usr/bin/virtuoso-t
isql_bin=/usr/bin/isql-vt
virtuoso_template=/usr/share/virtuoso-opensource-7/virtuoso.ini

die() { echo "sparql-servers: $*" >&2; exit 1; }

install_oxigraph() {
  if ! "$oxigraph_bin" --version >/dev/null 2>&1; then
    echo "sparql-servers: setting up $venv (pip install oxigraph)" >&2
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet oxigraph
  fi
}

install_nginx() {
  if ! command -v nginx >/dev/null 2>&1 && [ ! -x /usr/sbin/nginx ]; then
    echo "sparql-servers: installing nginx-light" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    # The package would start its system service on port 80: a policy-rc.d forbids that during
    # the install (only if none is there already), this script runs its own instances.
    local policy=/usr/sbin/policy-rc.d made=0
    if [ ! -e "$policy" ]; then
      printf '#!/bin/sh\nexit 101\n' | $SUDO tee "$policy" >/dev/null && $SUDO chmod 755 "$policy" && made=1
    fi
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq nginx-light >/dev/null 2>&1 ||
      { $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq && $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq nginx-light >/dev/null; }
    # (an `if`, not `[ ] && rm`: where a policy was there already, as Docker images ship one,
    # that list's status 1 would end the function, and set -e the set-up)
    if [ "$made" = 1 ]; then $SUDO rm -f "$policy"; fi
  fi
}

nginx_bin() { command -v nginx 2>/dev/null || echo /usr/sbin/nginx; }

# start_basic_front DIR BACKEND_PORT: nginx with HTTP basic authentication on DIR's port
# "basic", proxying to 127.0.0.1:BACKEND_PORT; sets front_pid, front_base and front_password.
start_basic_front() {
  local dir="$1" backend="$2" port
  install_nginx
  port="$(port_of "$dir" basic)"
  if [ ! -s "$dir/basic-password" ]; then
    (umask 077 && random_secret >"$dir/basic-password")
  fi
  front_password="$(cat "$dir/basic-password")"
  (umask 077 && printf 'howmodels:%s\n' "$(openssl passwd -5 "$front_password")" >"$dir/htpasswd")
  mkdir -p "$dir/nginx-tmp"
  # Started as root, nginx's workers would run as nobody, who cannot read DIR (mode 700) and
  # the password file (600): they run as the user who starts it.
  local user_line=""
  [ "$(id -u)" -eq 0 ] && user_line="user $(id -un) $(id -gn);"
  cat >"$dir/nginx.conf" <<CONF
daemon off;
$user_line
worker_processes 1;
pid $dir/nginx.pid;
error_log $dir/nginx-error.log warn;
events { worker_connections 256; }
http {
  access_log off;
  client_body_temp_path $dir/nginx-tmp/body;
  proxy_temp_path $dir/nginx-tmp/proxy;
  fastcgi_temp_path $dir/nginx-tmp/fastcgi;
  uwsgi_temp_path $dir/nginx-tmp/uwsgi;
  scgi_temp_path $dir/nginx-tmp/scgi;
  client_max_body_size 0;
  server {
    listen 127.0.0.1:$port;
    auth_basic "howmodels";
    auth_basic_user_file $dir/htpasswd;
    location / {
      proxy_pass http://127.0.0.1:$backend;
      proxy_http_version 1.1;
      proxy_request_buffering off;
      proxy_buffering off;
      proxy_read_timeout 3600s;
      proxy_send_timeout 3600s;
    }
  }
}
CONF
  detach "$dir" "$dir/nginx.log" "$(nginx_bin)" -p "$dir" -c "$dir/nginx.conf" -e "$dir/nginx-error.log"
  front_pid=$!
  front_base="http://127.0.0.1:$port"
  local i
  for i in $(seq 1 100); do
    [ "$(curl -s -o /dev/null -w '%{http_code}' --max-time 2 "$front_base/query")" = 401 ] && return 0
    kill -0 "$front_pid" 2>/dev/null || break
    sleep 0.1
  done
  cat "$dir/nginx.log" "$dir/nginx-error.log" >&2 2>/dev/null
  kill "$front_pid" 2>/dev/null || true
  return 1
}

install_virtuoso() {
  if [ ! -x "$virtuoso_bin" ] || [ ! -x "$isql_bin" ]; then
    echo "sparql-servers: installing virtuoso-opensource" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    # The package asks for a DBA password (debconf): preseeded so the install does not wait.
    # The package's own database (/var/lib) is not used by this script; its service is not
    # started here either.
    local pw
    pw="$(random_secret)"
    printf '%s\n' \
      "virtuoso-opensource-7 virtuoso-opensource-7/dba-password password $pw" \
      "virtuoso-opensource-7 virtuoso-opensource-7/dba-password-again password $pw" |
      $SUDO debconf-set-selections
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq virtuoso-opensource >/dev/null 2>&1 ||
      { $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq && $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq virtuoso-opensource >/dev/null; }
  fi
}

random_secret() { python3 -c 'import secrets; print(secrets.token_hex(12))'; }

free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'
}

# detach CWD LOG CMD...: runs CMD in CWD in a session of its own, in the background, its output
# to LOG and every other descriptor closed (a pipe of the caller left open in the server would
# keep the caller waiting for its end); $! is the server's pid.
detach() {
  local cwd="$1" log="$2"
  shift 2
  (
    cd "$cwd"
    for fd in /proc/$BASHPID/fd/*; do
      fd="${fd##*/}"
      [ "$fd" -gt 2 ] 2>/dev/null && eval "exec $fd>&-"
    done
    exec setsid "$@" >"$log" 2>&1 </dev/null
  ) &
}

# port_of DIR NAME: the port NAME of the server on DIR: the one it had before (DIR/NAME.port),
# so that a restarted server is found at the same URLs, else a free one.
port_of() {
  local f="$1/$2.port" p
  if [ ! -s "$f" ]; then
    p="$(free_port)"
    while grep -qx "$p" "$1"/*.port 2>/dev/null; do p="$(free_port)"; done
    printf '%s\n' "$p" >"$f"
  fi
  cat "$f"
}

# wait_ready URL PID: until URL answers an ASK query (or the process died / 60 s passed).
wait_ready() {
  local url="$1" pid="$2" i
  for i in $(seq 1 600); do
    if curl -sf -o /dev/null --max-time 2 -H 'Accept: application/sparql-results+json' \
      --data-urlencode 'query=ASK {}' "$url"; then
      return 0
    fi
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

start_oxigraph() {
  local dir="$1" ro="$2" port pid cmd=serve
  install_oxigraph
  [ "$ro" = 1 ] && cmd=serve-read-only
  port="$(port_of "$dir" http)"
  mkdir -p "$dir/data"
  # serve-read-only opens an existing database only: a fresh directory gets an empty one first.
  if [ "$ro" = 1 ] && [ ! -e "$dir/data/CURRENT" ]; then
    "$oxigraph_bin" load --location "$dir/data" --format nt </dev/null >>"$dir/server.log" 2>&1 ||
      { cat "$dir/server.log" >&2; die "oxigraph: could not create an empty database in $dir/data"; }
  fi
  detach "$dir" "$dir/server.log" "$oxigraph_bin" "$cmd" --location "$dir/data" --bind "127.0.0.1:$port"
  pid=$!
  local base="http://127.0.0.1:$port"
  wait_ready "$base/query" "$pid" ||
    { cat "$dir/server.log" >&2; kill "$pid" 2>/dev/null || true; die "oxigraph did not start on $base"; }
  start_basic_front "$dir" "$port" ||
    { kill "$pid" 2>/dev/null || true; die "nginx (basic authentication in front of oxigraph) did not start"; }
  write_env "$dir" "kind=oxigraph pid=$pid front_pid=$front_pid query=$base/query update=$base/update store=$base/store user=howmodels password=$front_password auth_query=$front_base/query auth_update=$front_base/update auth_store=$front_base/store"
}

start_virtuoso() {
  local dir="$1" ro="$2" sql http pid
  install_virtuoso
  sql="$(port_of "$dir" sql)"
  http="$(port_of "$dir" http)"
  mkdir -p "$dir/db"
  local db="$dir/db"
  # The template with this instance's files, ports and limits.
  sed -e "s#/var/lib/virtuoso-opensource-7/db#$db#g" \
    -e "s#^ServerPort\(\s*\)= 1111#ServerPort\1= 127.0.0.1:$sql#" \
    -e "s#^ServerPort\(\s*\)= 8890#ServerPort\1= 127.0.0.1:$http#" \
    -e "s#^DefaultHost\(\s*\)= localhost:8890#DefaultHost\1= 127.0.0.1:$http#" \
    -e "s#^ResultSetMaxRows\(\s*\)= 10000#ResultSetMaxRows\1= 100000000#" \
    -e "s#^DirsAllowed\(\s*\)= \.#DirsAllowed\1= ., $dir#" \
    "$virtuoso_template" >"$dir/virtuoso.ini"
  grep -q "127.0.0.1:$http" "$dir/virtuoso.ini" || die "could not write $dir/virtuoso.ini"
  local fresh=0
  [ -f "$db/virtuoso.db" ] || fresh=1
  detach "$db" "$dir/server.log" "$virtuoso_bin" +foreground +configfile "$dir/virtuoso.ini"
  pid=$!
  local base="http://127.0.0.1:$http"
  wait_ready "$base/sparql" "$pid" ||
    { tail -20 "$dir/server.log" "$db/virtuoso.log" >&2 2>/dev/null; kill "$pid" 2>/dev/null || true
      die "virtuoso did not start on $base"; }
  local dba password
  if [ "$fresh" = 1 ]; then
    dba="$(random_secret)"
    password="$(random_secret)"
    # One isql script: the grants, the user, then the new dba password (last, since it is the
    # one isql logs in with).
    "$isql_bin" "127.0.0.1:$sql" dba dba >"$dir/isql.log" 2>&1 <<SQL ||
$( [ "$ro" = 1 ] || echo 'GRANT SPARQL_UPDATE TO "SPARQL";' )
DB.DBA.USER_CREATE ('howmodels', '$password');
GRANT SPARQL_UPDATE TO "howmodels";
GRANT SPARQL_SELECT TO "howmodels";
USER_SET_PASSWORD ('dba', '$dba');
SQL
      { cat "$dir/isql.log" >&2; kill "$pid"; die "isql-vt could not set up $dir"; }
    grep -q -E '^\*\*\* Error' "$dir/isql.log" &&
      { cat "$dir/isql.log" >&2; kill "$pid"; die "isql-vt could not set up $dir"; }
    printf '%s\n' "$dba" >"$dir/dba-password"
    printf '%s\n' "$password" >"$dir/user-password"
    chmod 600 "$dir/dba-password" "$dir/user-password"
  fi
  password="$(cat "$dir/user-password")"
  write_env "$dir" "kind=virtuoso pid=$pid query=$base/sparql update=$base/sparql store=$base/sparql-graph-crud user=howmodels password=$password auth_query=$base/sparql-auth auth_update=$base/sparql-auth auth_store=$base/sparql-graph-crud-auth sql_port=$sql"
}

write_env() {
  local dir="$1" line="$2"
  (umask 077 && printf '%s\n' "$line" >"$dir/server.env")
  printf '%s\n' "$line"
}

stop_server() {
  local dir="$1" pid front
  [ -f "$dir/server.env" ] || die "no server.env in $dir"
  pid="$(sed -n 's/.* pid=\([0-9]*\).*/\1/p' "$dir/server.env")"
  [ -n "$pid" ] || die "no pid in $dir/server.env"
  front="$(sed -n 's/.*front_pid=\([0-9]*\).*/\1/p' "$dir/server.env")"
  [ -n "$front" ] && stop_pid "$front"
  stop_pid "$pid"
}

stop_pid() {
  local pid="$1" i
  kill "$pid" 2>/dev/null || return 0
  for i in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
}

case "${1:-}" in
  install)
    case "${2:-all}" in
      oxigraph) install_oxigraph; install_nginx ;;
      virtuoso) install_virtuoso ;;
      all) install_oxigraph; install_nginx; install_virtuoso ;;
      *) die "install oxigraph|virtuoso|all" ;;
    esac ;;
  start)
    [ $# -ge 3 ] || die "start oxigraph|virtuoso DIR [--read-only]"
    ro=0
    [ "${4:-}" = "--read-only" ] && ro=1
    mkdir -p "$3"
    dir="$(cd "$3" && pwd)"
    case "$2" in
      oxigraph) start_oxigraph "$dir" "$ro" ;;
      virtuoso) start_virtuoso "$dir" "$ro" ;;
      *) die "start oxigraph|virtuoso DIR" ;;
    esac ;;
  stop)
    [ $# -ge 2 ] || die "stop DIR"
    stop_server "$2" ;;
  *)
    sed -n '2,35p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2 ;;
esac
