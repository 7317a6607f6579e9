# One IATA Baggage Source Message (BSM, IATA RP 1745) as received from check-in,
# with the fields the cell needs parsed out of it. Published on /cell/bsm.

# Bag category (dissertation): what is known about the mass distribution of the flight's bags.
uint8 CATEGORY_UNKNOWN=0             # not determined (only when valid is false)
uint8 CATEGORY_CHARTER=1             # charter flight
uint8 CATEGORY_SCHEDULED_SHUTTLE=2   # scheduled shuttle route
uint8 CATEGORY_OTHER=3               # any other flight

std_msgs/Header header    # stamp: time the BSM was received; frame_id: unused (empty)
string raw_text           # the raw BSM text as received, lines separated by line feeds
string tag_number         # 10-digit licence plate of the bag tag (.N element), e.g. "0220123456"
string flight             # airline designator + flight number (.F element), e.g. "LH400"
string flight_date        # flight date, DDMMM, e.g. "13DEC"
string destination        # IATA 3-letter airport code of the destination, e.g. "JFK"
uint16 pieces             # number of pieces checked in under this BSM (.W element), 1
bool weight_known         # true if the BSM carries the bag's weight (.W element)
float64 weight_kg         # weight of the bag, kg; NaN when weight_known is false
uint8 category            # one of CATEGORY_*, 1..3 for a valid message
bool valid                # true if raw_text parsed into the fields above
string reject_reason      # why the message was rejected; empty when valid
