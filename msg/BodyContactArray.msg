# The robot's contacts other than its soles' (chidori_sim, topic body_contacts): published while
# any exists, and once empty when the last one ends.
Header header                   # the world (map) frame and the physics step's time
BodyContact[] contacts
