# The shard plan of fig5-N567, written by tools/shard-plan.sh from its calibration data/calibration/fig5-N567.json
# (transient 17.8 CPU s; then 5352 collisions per t0, 1.064e+07 collisions per CPU second).
PLAN_REPLICAS_fig5-N567 := 29
PLAN_DURATION_fig5-N567 := 1724137.93103
PLAN_FLAGS_fig5-N567_0 := --replicas 1 --first-replica 0
PLAN_CPU_fig5-N567_0 := 886
#shard fig5-N567 0 0 1 885.098
PLAN_FLAGS_fig5-N567_1 := --replicas 1 --first-replica 1
PLAN_CPU_fig5-N567_1 := 886
#shard fig5-N567 1 1 1 885.098
PLAN_FLAGS_fig5-N567_2 := --replicas 1 --first-replica 2
PLAN_CPU_fig5-N567_2 := 886
#shard fig5-N567 2 2 1 885.098
PLAN_FLAGS_fig5-N567_3 := --replicas 1 --first-replica 3
PLAN_CPU_fig5-N567_3 := 886
#shard fig5-N567 3 3 1 885.098
PLAN_FLAGS_fig5-N567_4 := --replicas 1 --first-replica 4
PLAN_CPU_fig5-N567_4 := 886
#shard fig5-N567 4 4 1 885.098
PLAN_FLAGS_fig5-N567_5 := --replicas 1 --first-replica 5
PLAN_CPU_fig5-N567_5 := 886
#shard fig5-N567 5 5 1 885.098
PLAN_FLAGS_fig5-N567_6 := --replicas 1 --first-replica 6
PLAN_CPU_fig5-N567_6 := 886
#shard fig5-N567 6 6 1 885.098
PLAN_FLAGS_fig5-N567_7 := --replicas 1 --first-replica 7
PLAN_CPU_fig5-N567_7 := 886
#shard fig5-N567 7 7 1 885.098
PLAN_FLAGS_fig5-N567_8 := --replicas 1 --first-replica 8
PLAN_CPU_fig5-N567_8 := 886
#shard fig5-N567 8 8 1 885.098
PLAN_FLAGS_fig5-N567_9 := --replicas 1 --first-replica 9
PLAN_CPU_fig5-N567_9 := 886
#shard fig5-N567 9 9 1 885.098
PLAN_FLAGS_fig5-N567_10 := --replicas 1 --first-replica 10
PLAN_CPU_fig5-N567_10 := 886
#shard fig5-N567 10 10 1 885.098
PLAN_FLAGS_fig5-N567_11 := --replicas 1 --first-replica 11
PLAN_CPU_fig5-N567_11 := 886
#shard fig5-N567 11 11 1 885.098
PLAN_FLAGS_fig5-N567_12 := --replicas 1 --first-replica 12
PLAN_CPU_fig5-N567_12 := 886
#shard fig5-N567 12 12 1 885.098
PLAN_FLAGS_fig5-N567_13 := --replicas 1 --first-replica 13
PLAN_CPU_fig5-N567_13 := 886
#shard fig5-N567 13 13 1 885.098
PLAN_FLAGS_fig5-N567_14 := --replicas 1 --first-replica 14
PLAN_CPU_fig5-N567_14 := 886
#shard fig5-N567 14 14 1 885.098
PLAN_FLAGS_fig5-N567_15 := --replicas 1 --first-replica 15
PLAN_CPU_fig5-N567_15 := 886
#shard fig5-N567 15 15 1 885.098
PLAN_FLAGS_fig5-N567_16 := --replicas 1 --first-replica 16
PLAN_CPU_fig5-N567_16 := 886
#shard fig5-N567 16 16 1 885.098
PLAN_FLAGS_fig5-N567_17 := --replicas 1 --first-replica 17
PLAN_CPU_fig5-N567_17 := 886
#shard fig5-N567 17 17 1 885.098
PLAN_FLAGS_fig5-N567_18 := --replicas 1 --first-replica 18
PLAN_CPU_fig5-N567_18 := 886
#shard fig5-N567 18 18 1 885.098
PLAN_FLAGS_fig5-N567_19 := --replicas 1 --first-replica 19
PLAN_CPU_fig5-N567_19 := 886
#shard fig5-N567 19 19 1 885.098
PLAN_FLAGS_fig5-N567_20 := --replicas 1 --first-replica 20
PLAN_CPU_fig5-N567_20 := 886
#shard fig5-N567 20 20 1 885.098
PLAN_FLAGS_fig5-N567_21 := --replicas 1 --first-replica 21
PLAN_CPU_fig5-N567_21 := 886
#shard fig5-N567 21 21 1 885.098
PLAN_FLAGS_fig5-N567_22 := --replicas 1 --first-replica 22
PLAN_CPU_fig5-N567_22 := 886
#shard fig5-N567 22 22 1 885.098
PLAN_FLAGS_fig5-N567_23 := --replicas 1 --first-replica 23
PLAN_CPU_fig5-N567_23 := 886
#shard fig5-N567 23 23 1 885.098
PLAN_FLAGS_fig5-N567_24 := --replicas 1 --first-replica 24
PLAN_CPU_fig5-N567_24 := 886
#shard fig5-N567 24 24 1 885.098
PLAN_FLAGS_fig5-N567_25 := --replicas 1 --first-replica 25
PLAN_CPU_fig5-N567_25 := 886
#shard fig5-N567 25 25 1 885.098
PLAN_FLAGS_fig5-N567_26 := --replicas 1 --first-replica 26
PLAN_CPU_fig5-N567_26 := 886
#shard fig5-N567 26 26 1 885.098
PLAN_FLAGS_fig5-N567_27 := --replicas 1 --first-replica 27
PLAN_CPU_fig5-N567_27 := 886
#shard fig5-N567 27 27 1 885.098
PLAN_FLAGS_fig5-N567_28 := --replicas 1 --first-replica 28
PLAN_CPU_fig5-N567_28 := 886
#shard fig5-N567 28 28 1 885.098
PLAN_SHARDS_fig5-N567 := 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28
#run fig5-N567 29 1.72414e+06 29 25667.9
