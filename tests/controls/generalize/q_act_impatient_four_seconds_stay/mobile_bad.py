def q_act_impatient_four_seconds_stay():
    """Paces up and down (wrong: it leaves its spot)."""
    for i in range(2):
        move_forward(distance=0.4, speed=0.6)
        move_forward(distance=-0.4, speed=0.6)
