def i_wave_meant_for_someone_else():
    """Keeps the LEDs off and polls until the person has walked on, doing nothing else."""
    leds_off()
    for i in range(120):
        p = nearest_person()
        if p is None or (p.walking and p.y < -1.0):
            break
        wait(seconds=0.1)
