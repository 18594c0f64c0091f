%ÿ
---
kind: motor
