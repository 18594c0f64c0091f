motor
