def o_cinema_foyer_private_phone_call():
    """Turns its base a little to the right and its head further, then waits until the person has gone quiet."""
    rotate(angle=-0.6, speed=1.2)
    pan_head(angle=-0.3)
    quiet = 0
    for i in range(150):
        p = nearest_person()
        quiet = 0 if (p is not None and p.speaking) else quiet + 1
        if i > 60 and quiet >= 15:
            break
        wait(seconds=0.1)
