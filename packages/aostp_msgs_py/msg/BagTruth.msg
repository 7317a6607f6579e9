# Simulation-only ground truth of one bag: its real mass. Published on /sim/bag_truth by the
# check-in simulator (reliable, transient local, depth 1000) for the simulated controller's
# plant; a real cell has no such topic, and the planner and estimator must not subscribe to it.

std_msgs/Header header    # stamp: time the bag was checked in
string tag_number         # 10-digit licence plate of the bag tag, as in the bag's BSM
float64 true_mass_kg      # true mass of the bag, kg (the payload the plant carries)
