# GitHub Classroom autograding with sheen (docs/deploy.md, "GitHub Classroom"):
# copy this file into the assignment's template repository as
# .github/workflows/classroom.yml and set SHEEN_REPOSITORY to the course's
# copy of sheen. Every push grades the student's glsl/ folder: the score goes
# to GitHub Classroom through autograding-grading-reporter (partial credit
# as sheen gives it), the table to the job summary, the HTML report and the
# JUnit XML to an artifact.
name: Autograding Tests
on:
  push:
  workflow_dispatch:
  repository_dispatch:
permissions:
  checks: write
  actions: read
  contents: read
env:
  SHEEN_REPOSITORY: course-org/sheen  # the course's copy of sheen
  SHEEN_REF: main
jobs:
  run-autograding-tests:
    runs-on: ubuntu-24.04
    if: github.actor != 'github-classroom[bot]'
    timeout-minutes: 20
    env:
      SHEEN: sheen/build/sheen
      LIBGL_ALWAYS_SOFTWARE: "1"
    steps:
      - name: Check out the submission
        uses: actions/checkout@v4
      - name: Check out sheen
        uses: actions/checkout@v4
        with:
          repository: ${{ env.SHEEN_REPOSITORY }}
          ref: ${{ env.SHEEN_REF }}
          path: sheen
      - name: Cache the sheen build
        uses: actions/cache@v4
        with:
          path: sheen/build
          key: sheen-build-${{ runner.os }}-${{ hashFiles('sheen/CMakeLists.txt', 'sheen/harness/**') }}
      - name: Build sheen
        run: sheen/scripts/setup -DBUILD_TESTING=OFF -DSHEEN_BENCHMARKS=OFF -DSHEEN_LTO=OFF
      - name: Grade
        # Exit 1 means not every task passed: a grade, not a failure of this step.
        run: |
          status=0
          "$SHEEN" grade glsl --out out/grade --summary-md "$GITHUB_STEP_SUMMARY" --junit out/junit.xml || status=$?
          [ "$status" -le 1 ]
      - name: Score
        id: sheen
        run: python3 sheen/examples/github-classroom/classroom_result.py out/grade/grade.json >>"$GITHUB_OUTPUT"
      - name: Report the score to GitHub Classroom
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          SHEEN_RESULTS: ${{ steps.sheen.outputs.result }}
        with:
          runners: sheen
      - name: Upload the HTML report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: sheen-report
          path: |
            out/grade/report.html
            out/junit.xml
