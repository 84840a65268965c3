# expect: empty file
