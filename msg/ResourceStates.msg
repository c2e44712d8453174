# Every resource of the skill layer, published together each period.
# header.stamp is the time the states were read.
std_msgs/Header header
ResourceState[] resources
