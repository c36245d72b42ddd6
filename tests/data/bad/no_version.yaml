# expect: :1:1: version: | no version key
name: unversioned
seed: 2
