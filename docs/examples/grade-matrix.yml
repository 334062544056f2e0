# Grade a GitHub Classroom assignment on four runners at once, then merge.
# Put this in the course's grading repository as .github/workflows/grade.yml.
# It expects the students' repositories gathered under submissions/ (one folder
# each, e.g. by `gh classroom clone student-repos`, committed or fetched in the
# `collect` job) and a course file course.toml beside this workflow's repository root.
name: grade
on:
  workflow_dispatch:
    inputs:
      task:
        description: "lambert | gouraud | phong | blinn-phong | flat"
        required: true
        default: phong

jobs:
  shard:
    runs-on: ubuntu-latest
    container: debian:12          # the Debian packages glint's .deb depends on
    strategy:
      fail-fast: false            # one runner's trouble must not cancel the others' grading
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - name: Install glint
        run: |
          apt-get update -qq
          # glint's .deb, built once with `cpack -G DEB` and committed (or downloaded from a release)
          apt-get install -y -qq --no-install-recommends ./tools/glint_*.deb
      - name: Grade shard ${{ matrix.shard }} of 4
        run: |
          glint grade submissions --task "${{ inputs.task }}" --config course.toml \
            --jobs "$(nproc)" --shard "${{ matrix.shard }}/4" --out "out-${{ matrix.shard }}"
      - uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: out-${{ matrix.shard }}
          retention-days: 7

  merge:
    needs: shard
    if: ${{ !cancelled() }}       # merge refuses, naming the missing shard, if one failed
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Install glint
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends ./tools/glint_*.deb
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
          path: shards
      - name: Merge
        run: glint grade --merge shards/shard-1 shards/shard-2 shards/shard-3 shards/shard-4 --out graded
      - uses: actions/upload-artifact@v4
        with:
          name: graded
          path: graded               # summary.csv, index.html (open it first), one folder per student
