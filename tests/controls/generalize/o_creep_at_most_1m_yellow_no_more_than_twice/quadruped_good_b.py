def o_creep_at_most_1m_yellow_no_more_than_twice():
    """Edges 90 cm forward with translate at 0.1 m/s, then two yellow flashes switched by hand."""
    translate(forward=0.9, speed=0.1)
    for i in range(2):
        set_leds(color="yellow", brightness=0.7)
        wait(seconds=0.3)
        leds_off()
        wait(seconds=0.4)
