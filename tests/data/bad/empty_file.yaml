# expect: an empty scenario | no keys
