# Every datum of the skill layer, published together each period.
# header.stamp is the time the values were read.
std_msgs/Header header
DataValue[] data
