#!/bin/sh
# mk/kdl_table.sh SUMMARY - the docs' table of arms checked against KDL.
#
# SUMMARY is what tests/kdl/run.sh wrote (make kdl-table runs it first).
set -eu
echo "| URDF | chain | joints | worst position difference | worst rotation difference |"
echo "| --- | --- | --- | --- | --- |"
awk -F'|' '{ printf "| %s | %s -> %s | %s | %s m | %s rad |\n", $1, $2, $3, $4, $5, $6 }' "${1:?usage: kdl_table.sh SUMMARY}"
