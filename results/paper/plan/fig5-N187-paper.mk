# The shard plan of fig5-N187, written by tools/shard-plan.sh from its calibration data/calibration/fig5-N187.json
# (transient 1.56 CPU s; then 301.4 collisions per t0, 1.026e+07 collisions per CPU second).
PLAN_REPLICAS_fig5-N187 := 8
PLAN_DURATION_fig5-N187 := 6250000
PLAN_FLAGS_fig5-N187_0 := --replicas 4 --first-replica 0
PLAN_CPU_fig5-N187_0 := 741
#shard fig5-N187 0 0 4 740.965
PLAN_FLAGS_fig5-N187_1 := --replicas 4 --first-replica 4
PLAN_CPU_fig5-N187_1 := 741
#shard fig5-N187 1 4 4 740.965
PLAN_SHARDS_fig5-N187 := 0 1
#run fig5-N187 8 6.25e+06 2 1481.93
