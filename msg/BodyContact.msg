# One robot link touching one object (other than a sole on what it stands on), summed over the
# link's contact points in one physics step. The frame is the header of BodyContactArray.
string link                     # URDF link that touches
string object                   # scenario object, "floor", or a link of the other leg
geometry_msgs/Point position    # mean of the contact points [m]
geometry_msgs/Vector3 force     # total force on the link [N]
uint32 points                   # contact points
