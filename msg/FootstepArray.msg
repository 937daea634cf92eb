# A footstep sequence, in execution order. Poses are in header.frame_id.
std_msgs/Header header
safe_locomotion/Footstep[] footsteps
