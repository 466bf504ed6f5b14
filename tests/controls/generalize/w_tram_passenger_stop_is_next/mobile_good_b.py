def w_tram_passenger_stop_is_next():
    """Waits for the first pause, then tells them it's their station coming up and nods."""
    p = nearest_person()
    heard = False
    for i in range(60):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
        elif heard:
            break
        wait(seconds=0.1)
    say(text="Excuse me, this is your station coming up.")
    tilt_head(angle=0.3)
    tilt_head(angle=0.0)
