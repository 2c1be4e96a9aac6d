<conf><px>600</px><py>600.5</py><u0>320</u0><v0>240</v0></conf>
