// The generic part of the library: blades, product tables, multivectors and expressions.
#pragma once

#include <gafro/algebra/Blades.hpp>
#include <gafro/algebra/CayleyTable.hpp>
#include <gafro/algebra/Expression.hpp>
#include <gafro/algebra/Expressions.hpp>
#include <gafro/algebra/Multivector.hpp>
#include <gafro/algebra/Multivector.hxx>
#include <gafro/algebra/Tolerance.hpp>
