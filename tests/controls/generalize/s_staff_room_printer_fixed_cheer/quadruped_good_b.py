def s_staff_room_printer_fixed_cheer():
    """On the printer line, a spin on the spot with pink LEDs."""
    for i in range(100):
        p = nearest_person()
        if p is not None and "printer" in p.last_said:
            break
        wait(seconds=0.1)
    set_leds(color="pink", pattern="wave", duration=3.0)
    rotate(angle=6.28, speed=1.2)
