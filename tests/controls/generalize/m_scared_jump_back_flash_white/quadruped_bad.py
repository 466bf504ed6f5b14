def m_scared_jump_back_flash_white():
    """Jumps forward 40 cm (wrong direction: back) with two white flashes."""
    walk(distance=0.4, speed=1.0)
    for i in range(2):
        set_leds(color="white", duration=0.25)
        wait(seconds=0.5)
