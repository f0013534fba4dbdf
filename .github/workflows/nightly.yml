# Nightly parameter sweep of the reference well (issues 5 and 14): the shard matrix runs
# `.ci/nightly shard K/N` (one shard per job), the merge job joins the shards, appends the
# summary to the history carried between nights in the Actions cache, and redraws the trend.
# The grid is .ci/nightly's default (128 points); SHARDS must divide it and match the
# matrix. tests/workflow.rs checks both, and that every command this file runs parses.
name: nightly sweep

on:
  schedule:
    - cron: "17 2 * * *"
  workflow_dispatch:

env:
  SHARDS: "4"
  OUT: reports/nightly
  CARGO_TERM_COLOR: never

jobs:
  shard:
    runs-on: ubuntu-latest
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - run: cargo build --release --locked
      - run: .ci/nightly shard ${{ matrix.shard }}/${{ env.SHARDS }}
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: reports/nightly/shards/

  merge:
    needs: shard
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@stable
      - run: cargo build --release --locked
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
          path: reports/nightly/shards/
          merge-multiple: true
      # Caches are immutable: each night saves a new key and restores the latest one.
      - uses: actions/cache/restore@v4
        with:
          path: reports/nightly/history.jsonl
          key: nightly-history-${{ github.run_id }}
          restore-keys: nightly-history-
      - run: .ci/nightly merge ${{ env.SHARDS }}
      - uses: actions/cache/save@v4
        with:
          path: reports/nightly/history.jsonl
          key: nightly-history-${{ github.run_id }}
      - uses: actions/upload-artifact@v4
        with:
          name: nightly-sweep
          path: reports/nightly/
