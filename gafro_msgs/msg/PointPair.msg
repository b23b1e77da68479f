# A real point pair: its two points. gafro orders them as PointPair::getPoints does, and a round trip
# preserves the pair's orientation (first ^ second). An imaginary point pair has no real points: send it
# as a Multivector.
geometry_msgs/Point first
geometry_msgs/Point second
