// Operator_nodes.pro -- hat functions, piecewise linear in r = X[], on the
// operator nodes r_1 < ... < r_N listed in OpNodesFile as "count, then
// j r_j pairs" with sentinels j = 0 (r far left) and j = N+1 (r far right).
// OpHat[] is the hat of node $OpNode (a run-time variable set by the
// resolution's loop).
DefineConstant[ OpNodesFile = {"opnodes.txt", Name "Input/FE/4Operator node table", Visible 0} ];
Function {
  op_tbl() = ListFromFile[ OpNodesFile ];
  op_rj[]  = InterpolationLinear[ $OpNode ]{ op_tbl() };
  op_rjm[] = InterpolationLinear[ $OpNode - 1 ]{ op_tbl() };
  op_rjp[] = InterpolationLinear[ $OpNode + 1 ]{ op_tbl() };
  OpHat[]  = Max[ 0., Min[ (X[] - op_rjm[]) / (op_rj[] - op_rjm[]),
                           (op_rjp[] - X[]) / (op_rjp[] - op_rj[]) ] ];
}
