def m_scared_jump_back_flash_white():
    """The white blink starts as it backs off, one second of it: two flashes."""
    set_light(color="white", pattern="blink", duration=1.0)
    move_forward(distance=-0.4, speed=0.6)
    wait(seconds=0.8)
