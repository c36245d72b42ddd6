not xml at all {
