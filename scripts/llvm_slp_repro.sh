#!/usr/bin/env bash
# Reproduces the compiler fault behind the wrong corrugated results of an early engine built with
# AVX-512 enabled crate-wide (docs/transport.md, "Build"): the engine as of commit c88144e, built
# for x86-64-v4 with one codegen unit and no LTO, is optimised by rustc into an LLVM module that
# fails LLVM's own verifier ("Instruction does not dominate all uses!", first broken after the SLP
# vectorizer), and verifies with the SLP vectorizer's horizontal reductions turned off; then the
# reduced module scripts/llvm-slp-reduced.ll, 88 lines, through the SLP vectorizer alone.
# Nothing is run, so any x86-64 host will do. Needs the repository's history and rustup's
# llvm-tools component (`rustup component add llvm-tools`, for `opt`). Two release builds, a minute or two.
set -euo pipefail
cd "$(dirname "$0")/.."
commit=c88144e
work=$(mktemp -d)
trap 'git worktree remove --force "$work/src" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git worktree add --quiet --detach "$work/src" "$commit"
opt="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/opt"
[ -x "$opt" ] || { echo "no $opt: run 'rustup component add llvm-tools' first" >&2; exit 2; }
rustc -vV | grep -E '^(release|LLVM version)'
check() { # $1: a label; $2: RUSTFLAGS besides the target
    local target="$work/target-$1"
    (cd "$work/src" && CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 \
        RUSTFLAGS="-C target-cpu=x86-64-v4 -C save-temps $2" CARGO_TARGET_DIR="$target" \
        cargo build --quiet --release -p skinage-mc --lib)
    local module
    module=$(ls "$target"/release/deps/skinage_mc-*.rcgu.bc | grep -v no-opt)
    if ("$opt" -passes=verify -disable-output "$module") 2>"$work/$1.log"; then
        echo "$1: rustc's optimised module of skinage_mc verifies"
    else
        echo "$1: rustc's optimised module of skinage_mc is broken:"
        head -3 "$work/$1.log"
    fi
}
check "default passes" ""
check "no horizontal SLP reductions" "-C llvm-args=-slp-vectorize-hor=false"
if ("$opt" -passes=slp-vectorizer,verify -disable-output scripts/llvm-slp-reduced.ll) 2>"$work/reduced.log"; then
    echo "reduced module: verifies after the SLP vectorizer"
else
    echo "reduced module: broken by the SLP vectorizer:"
    head -3 "$work/reduced.log"
fi
