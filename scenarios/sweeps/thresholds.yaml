# The paper's two 50 % thresholds swept together: the corruption ratio above which the environment
# counts as dynamic (t3/t4: the update is skipped) and the reliability below which the estimate is
# not reliable (t7/t8), each 30-70 %, over the crowd of Fig. 8 and the global-to-local run of
# Fig. 6, seeds 1-100 in every cell (2 x 25 x 100 = 5000 jobs; docs/thresholds/ has the report, its
# command and run time). Success = every expectation of the scenario holds, the published-error one
# (no wrong pose published in P16) included. For a quick look: --shard 0/5 runs every fifth job.
scenarios:
  - ../paper/fig8_crowd.yaml
  - ../paper/fig6_global_to_local.yaml
grid:
  thresholds.corruption_percent: {from: 30, to: 70, step: 10}
  thresholds.reliability_percent: {from: 30, to: 70, step: 10}
seeds: {from: 1, count: 100}
metrics: [final_error_m, max_error_m, first_p16_s, max_corruption_percent,
          skipped_update_percent, wrong_published_scans, first_correct_p16_s]
