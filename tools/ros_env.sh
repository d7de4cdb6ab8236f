# Sourced by tools/run_*.sh and the Makefile's ROS targets: keep ROS 1 on the loopback interface unless
# the user chose otherwise. ROS 1 has no authentication: the master and every node's XML-RPC and TCPROS
# ports accept any caller that can reach them (README, "Security"). With ROS_IP=127.0.0.1 the master,
# every rospy node and every roscpp node's TCPROS server listen on 127.0.0.1 and advertise it; roscpp's
# XML-RPC server still listens on all interfaces (xmlrpcpp binds INADDR_ANY), so a firewall is still
# needed on a shared network.
# Left alone when the user set ROS_IP or ROS_HOSTNAME, or points ROS_MASTER_URI at another computer
# (loopback nodes could not be reached from there).
case "${ROS_MASTER_URI:-http://localhost:11311}" in
  http://localhost:* | http://127.*) _ros_master_local=1 ;;
  *) _ros_master_local=0 ;;
esac
if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ] && [ "$_ros_master_local" = 1 ]; then
  export ROS_IP=127.0.0.1
fi
unset _ros_master_local
