# A probability distribution of the payload (bag) mass. Published on /cell/flight_stats
# (flight statistics from the estimator) and embedded in plans as the nominal distribution.

uint8 NORMAL=0     # normal distribution N(mean_kg, stddev_kg^2)
uint8 UNIFORM=1    # uniform on [mean_kg - sqrt(3) stddev_kg, mean_kg + sqrt(3) stddev_kg]

std_msgs/Header header   # stamp: time the distribution was computed
float64 mean_kg          # mean of the bag mass, kg
float64 stddev_kg        # standard deviation of the bag mass, kg (0 = known exactly)
uint32 sample_count      # number of bags the estimate is based on; 0 for a prior
uint8 distribution       # one of NORMAL, UNIFORM
string source            # where it comes from: "category_prior", "flight_statistics" or "bsm"
