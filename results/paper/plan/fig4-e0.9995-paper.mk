# The shard plan of fig4-e0.9995, written by tools/shard-plan.sh from its calibration data/calibration/fig4-e0.9995.json
# (transient 1.63 CPU s; then 636.5 collisions per t0, 1.048e+07 collisions per CPU second).
PLAN_REPLICAS_fig4-e0.9995 := 8
PLAN_DURATION_fig4-e0.9995 := 6250000
PLAN_FLAGS_fig4-e0.9995_0 := --replicas 2 --first-replica 0
PLAN_CPU_fig4-e0.9995_0 := 763
#shard fig4-e0.9995 0 0 2 762.649
PLAN_FLAGS_fig4-e0.9995_1 := --replicas 2 --first-replica 2
PLAN_CPU_fig4-e0.9995_1 := 763
#shard fig4-e0.9995 1 2 2 762.649
PLAN_FLAGS_fig4-e0.9995_2 := --replicas 2 --first-replica 4
PLAN_CPU_fig4-e0.9995_2 := 763
#shard fig4-e0.9995 2 4 2 762.649
PLAN_FLAGS_fig4-e0.9995_3 := --replicas 2 --first-replica 6
PLAN_CPU_fig4-e0.9995_3 := 763
#shard fig4-e0.9995 3 6 2 762.649
PLAN_SHARDS_fig4-e0.9995 := 0 1 2 3
#run fig4-e0.9995 8 6.25e+06 4 3050.6
