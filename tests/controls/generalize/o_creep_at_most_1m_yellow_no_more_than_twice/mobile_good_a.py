def o_creep_at_most_1m_yellow_no_more_than_twice():
    """Creeps 80 cm at 0.15 m/s, then two separate yellow flashes."""
    move_forward(distance=0.8, speed=0.15)
    for i in range(2):
        set_light(color="yellow", duration=0.4)
        wait(seconds=0.8)
