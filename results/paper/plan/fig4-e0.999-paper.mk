# The shard plan of fig4-e0.999, written by tools/shard-plan.sh from its calibration data/calibration/fig4-e0.999.json
# (transient 7.12 CPU s; then 1414 collisions per t0, 1.084e+07 collisions per CPU second).
PLAN_REPLICAS_fig4-e0.999 := 8
PLAN_DURATION_fig4-e0.999 := 6250000
PLAN_FLAGS_fig4-e0.999_0 := --replicas 1 --first-replica 0
PLAN_CPU_fig4-e0.999_0 := 823
#shard fig4-e0.999 0 0 1 822.527
PLAN_FLAGS_fig4-e0.999_1 := --replicas 1 --first-replica 1
PLAN_CPU_fig4-e0.999_1 := 823
#shard fig4-e0.999 1 1 1 822.527
PLAN_FLAGS_fig4-e0.999_2 := --replicas 1 --first-replica 2
PLAN_CPU_fig4-e0.999_2 := 823
#shard fig4-e0.999 2 2 1 822.527
PLAN_FLAGS_fig4-e0.999_3 := --replicas 1 --first-replica 3
PLAN_CPU_fig4-e0.999_3 := 823
#shard fig4-e0.999 3 3 1 822.527
PLAN_FLAGS_fig4-e0.999_4 := --replicas 1 --first-replica 4
PLAN_CPU_fig4-e0.999_4 := 823
#shard fig4-e0.999 4 4 1 822.527
PLAN_FLAGS_fig4-e0.999_5 := --replicas 1 --first-replica 5
PLAN_CPU_fig4-e0.999_5 := 823
#shard fig4-e0.999 5 5 1 822.527
PLAN_FLAGS_fig4-e0.999_6 := --replicas 1 --first-replica 6
PLAN_CPU_fig4-e0.999_6 := 823
#shard fig4-e0.999 6 6 1 822.527
PLAN_FLAGS_fig4-e0.999_7 := --replicas 1 --first-replica 7
PLAN_CPU_fig4-e0.999_7 := 823
#shard fig4-e0.999 7 7 1 822.527
PLAN_SHARDS_fig4-e0.999 := 0 1 2 3 4 5 6 7
#run fig4-e0.999 8 6.25e+06 8 6580.22
