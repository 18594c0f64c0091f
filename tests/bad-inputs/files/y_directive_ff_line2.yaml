%YAML 1.2
%þÿ x
---
kind: motor
